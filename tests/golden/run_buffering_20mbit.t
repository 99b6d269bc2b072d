$ tsim run configs/experiments/fast9_puma560_buffering.json | head -n 15
fast9_puma560_buffering: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     834.18     390.81  2.134    1421.21    3571.36     6/1    6995.67     2.98   0.25  fast9x2
prediction double    12     907.20     209.90  4.322    1511.59    3688.06     5/2    5483.44     2.74   0.23  fast9x2
modified              6     805.94     362.55  2.223    1494.59    3440.35     9/2    9114.69     3.09   0.51  fast9x1
modified double       6     819.85     362.55  2.261    1531.51    3718.59       -          -     3.03   0.51  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     421.15     389.86  1.080    1670.37    3202.51     7/1    5049.86     5.68   0.47  fast9x2
prediction double    12     313.51     212.24  1.477    1365.74    3275.61       -          -     7.63   0.64  fast9x2
modified              6     458.42     362.55  1.264    1421.02    2929.93       -          -     5.22   0.87  fast9x1
modified double       6     457.55     362.55  1.262    1780.29    3207.05    10/1    7153.61     5.23   0.87  fast9x1
