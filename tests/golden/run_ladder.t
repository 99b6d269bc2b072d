$ tsim run configs/experiments/fast9_puma560_ladder.json | head -n 13
fast9_puma560_ladder: 6 joints, 20 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     834.18     390.81  2.134    1421.21    3571.36     6/1    6995.67     2.97   0.25  fast9x2_ladder
prediction double    12     907.20     209.90  4.322    1511.59    3688.06     5/2    5483.44     2.74   0.23  fast9x2_ladder

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     420.21     389.86  1.078    1462.66    3202.51       -          -     5.68   0.47  fast9x2_ladder
prediction double    12     307.73     209.90  1.466    1261.62    3429.96       -          -     7.76   0.65  fast9x2_ladder

host I/O (host-fed period - free-running period): prediction 413.97 prediction double 599.47
