"""The fluid core: kernel, neighbour search, WCSPH rates, time integration.

It knows nothing of wavemakers, sponges or current generators; those are parts
(:mod:`sph.parts`) that the solver calls through a fixed set of hooks.
"""
