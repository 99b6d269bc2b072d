$ tsim run configs/experiments/fast9_puma560_buffering.json | head -n 15
fast9_puma560_buffering: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     991.37     428.36  2.314    1749.46    4406.30     3/1    5824.96     2.78   0.23  fast9x2
prediction double    12    1006.47     234.25  4.297    1817.67    4558.29     6/1    7572.63     2.73   0.23  fast9x2
modified              6     833.29     406.65  2.049    1575.48    3714.79       -          -     3.30   0.55  fast9x1
modified double       6     836.93     406.65  2.058    1636.46    4024.91       -          -     3.29   0.55  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     452.00     415.01  1.089    1207.05    3992.55     6/1    5901.30     5.88   0.49  fast9x2
prediction double    12     379.57     234.25  1.620    1289.56    4094.87       -          -     7.00   0.58  fast9x2
modified              6     494.84     406.65  1.217    1541.62    3194.53       -          -     5.37   0.89  fast9x1
modified double       6     509.43     406.65  1.253    1931.33    3496.00       -          -     5.21   0.87  fast9x1
