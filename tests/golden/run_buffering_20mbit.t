$ tsim run configs/experiments/fast9_puma560_buffering.json | head -n 15
fast9_puma560_buffering: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     855.25     415.16  2.060    1488.21    3842.36     4/2    5661.85     3.22   0.27  fast9x2
prediction double    12     889.18     234.25  3.796    1540.97    3977.32     7/1    7491.35     3.09   0.26  fast9x2
modified              6     833.29     406.65  2.049    1575.48    3714.79       -          -     3.30   0.55  fast9x1
modified double       6     836.93     406.65  2.058    1636.46    4024.91       -          -     3.29   0.55  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     445.50     414.21  1.076    1751.38    3467.11     7/1    5455.96     5.96   0.50  fast9x2
prediction double    12     336.47     234.25  1.436    1439.46    3540.74    14/3    7449.20     7.89   0.66  fast9x2
modified              6     494.84     406.65  1.217    1541.62    3194.53       -          -     5.37   0.89  fast9x1
modified double       6     509.43     406.65  1.253    1931.33    3496.00       -          -     5.21   0.87  fast9x1
