# The tolerances the validation summary checks (workflow/scripts/publish.py; docs/validation/).
# Each entry: the table it reads, the column, how still water and the dam break reduce it over their rows,
# and the allowed range; short: its name in the README. Relative errors are fractions
# (0.05 = 5 %); signed: true for errors that have a sign (the others are sizes).
still_water:
  pressure_rms_error:  {column: p_rms_rel, reduce: max_abs, max: 0.02, short: "p RMS error", label: "pressure RMS error, probes > 2h deep"}
  mean_speed:          {column: speed_mean_max_m_s, reduce: max, max: 1.0e-3, unit: m/s, short: "mean speed", label: "mean fluid speed after 2 s"}
  max_speed:           {column: speed_max_m_s, reduce: max, max: 1.0e-2, unit: m/s, short: "max speed", label: "largest fluid speed after 2 s"}
dam_break:
  front_early:         {column: rel_error, reduce: max_abs, T_max: 1.5, max: 0.10, short: "front, T <= 1.5", label: "surge front against Koshizuka and Oka, T <= 1.5"}
  front_late:          {column: rel_error, reduce: max_abs, T_min: 1.5, short: "front, T > 1.5", label: "surge front, T > 1.5 (gate and bed friction not modelled: shown, not judged)"}
waves:
  H_rel_error:         {signed: true, max: 0.05, short: "H at 3L", label: "H at 3L against 2.34 cm"}
  L_rel_error:         {signed: true, max: 0.02, short: "L", label: "L from the gauge phases against Fenton"}
  Kr:                  {max: 0.05, short: "K_r", label: "reflection coefficient K_r"}
  u_crest_nrmse:       {max: 0.10, short: "u crest", label: "crest velocity NRMSE against Fenton (+ U)"}
  u_trough_nrmse:      {max: 0.10, short: "u trough", label: "trough velocity NRMSE"}
  u_mean_nrmse:        {max: 0.10, short: "u mean", label: "mean velocity NRMSE"}
currents:
  u_mean_nrmse:        {max: 0.05, short: "profile NRMSE", label: "mean velocity profile NRMSE against U"}
  u_depth_mean_rel_error: {signed: true, max: 0.02, short: "depth mean", label: "depth-mean velocity against U"}
  w_mean_max_over_U:   {max: 0.05, short: "max mean w/U", label: "largest mean vertical velocity over U"}
  fluid_rho_min_over_rho0: {min: 0.98, relative: false, short: "min rho/rho0", label: "smallest fluid density over rho0"}
  eta_3L_max_abs_m:    {max: 0.001, relative: false, unit: m, short: "max eta at 3L", label: "largest surface departure at 3L"}
