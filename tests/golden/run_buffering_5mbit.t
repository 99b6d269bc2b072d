$ tsim run configs/experiments/fast9_puma560_buffering.json --set link_speed_mbit_s=5 | head -n 15
fast9_puma560_buffering: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12    1390.29     858.07  1.620    2328.50    6201.48     4/1   10033.46     1.98   0.16  fast9x2
prediction double    12    1394.30     623.63  2.236    2342.80    6246.72     5/1    9016.85     1.97   0.16  fast9x2
modified              6    1286.59     406.65  3.164    2479.19    5520.16     5/1    9998.48     2.14   0.36  fast9x1
modified double       6    1293.47     406.65  3.181    2495.09    5700.82     5/1    9981.22     2.13   0.35  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     885.69     866.72  1.022    3464.44    5724.78     6/1    8273.36     3.00   0.25  fast9x2
prediction double    12     736.03     666.97  1.104    3962.29    5829.70    13/2   12339.64     3.61   0.30  fast9x2
modified              6     645.83     406.65  1.588    1728.95    4872.38    12/2   11610.27     4.11   0.69  fast9x1
modified double       6     530.96     406.65  1.306    1971.85    5124.50       -          -     5.00   0.83  fast9x1
