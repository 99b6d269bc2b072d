$ tsim run configs/experiments/fast9_puma560_wavefront.json | head -n 17
fast9_puma560_wavefront: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1423.05    1112.20  1.279    3389.32    2850.76     3/2    5612.76     1.00   1.00  fast9x1
prediction           12     803.54     337.04  2.384    1183.17    2554.87     4/1    4290.52     1.77   0.15  fast9x2
modified              6     763.01     280.35  2.722    1266.08    2460.49     5/2    4693.84     1.87   0.31  fast9x1
wavefront             6     701.75     280.35  2.503    6118.60    4429.02     1/2    4429.02     2.03   0.34  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1328.70    1112.20  1.195    4214.90    2621.90     1/2    2621.90     1.00   1.00  fast9x1
prediction           12     359.11     341.83  1.051    1555.33    2145.13     6/1    3293.44     3.70   0.31  fast9x2
modified              6     360.55     280.35  1.286    1357.46    1887.41     9/3    4553.26     3.69   0.61  fast9x1
wavefront             6     473.26     280.35  1.688    3127.84    2125.80       -          -     2.81   0.47  fast9x1

host I/O (host-fed period - free-running period): sequential 94.35 prediction 444.43 modified 402.46 wavefront 228.49
