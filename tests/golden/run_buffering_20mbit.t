$ tsim run configs/experiments/fast9_puma560_buffering.json | head -n 15
fast9_puma560_buffering: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     834.18     390.81  2.134    1421.21    3571.36     6/1    6995.67     2.97   0.25  fast9x2
prediction double    12     907.20     209.90  4.322    1511.59    3688.06     5/2    5483.44     2.74   0.23  fast9x2
modified              6     803.09     362.55  2.215    1501.51    3438.85     6/8    6819.85     3.09   0.51  fast9x1
modified double       6     820.17     362.55  2.262    1520.64    3713.68       -          -     3.03   0.50  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     420.21     389.86  1.078    1620.28    3202.51    15/1    8408.07     5.68   0.47  fast9x2
prediction double    12     312.38     212.16  1.472    1313.46    3429.96       -          -     7.64   0.64  fast9x2
modified              6     466.54     362.55  1.287    1417.72    2928.43       -          -     5.12   0.85  fast9x1
modified double       6     456.95     362.55  1.260    1733.15    3203.82    11/1    7598.71     5.22   0.87  fast9x1
