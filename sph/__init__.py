"""sph: a compact Numba WCSPH engine for a 2-D numerical wave-current tank.

After He, Wang, Gao, Xu and Shi (2017), "An SPH Numerical Wave-Current Tank".
Run ``python -m sph --help``.
"""
__version__ = "0.1.0"
