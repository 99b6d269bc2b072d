$ tsim run configs/experiments/fast9_puma560_buffering.json --set link_speed_mbit_s=5 | head -n 15
fast9_puma560_buffering: 6 joints, 40 samples, dt 0.001 s, float precision, hold predictor (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12    1599.88     790.57  2.024    2275.09    4939.64     3/1    6718.88     0.89   0.07  fast9x2
prediction double    12    1599.57     644.55  2.482    2284.90    4945.15     4/1    7067.47     0.89   0.07  fast9x2
modified              6    1397.33     280.35  4.984    2177.05    4241.63     5/1    8096.27     1.02   0.17  fast9x1
modified double       6    1400.01     280.35  4.994    2193.28    4965.07     5/1    8172.85     1.02   0.17  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
prediction           12     836.86     820.78  1.020    3122.18    4438.50     6/1    6747.79     1.59   0.13  fast9x2
prediction double    12     644.51     633.91  1.017    3672.67    4446.99     5/1    5309.73     2.06   0.17  fast9x2
modified              6     574.00     280.35  2.047    1552.61    3670.32    10/6    8142.69     2.31   0.39  fast9x1
modified double       6     425.72     280.35  1.519    1594.78    3686.13       -          -     3.12   0.52  fast9x1
