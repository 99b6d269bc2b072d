$ tsim run configs/experiments/fast9_puma560.json --set implementation=specialised | head -n 15
fast9_puma560: 6 joints, 20 samples, dt 0.001 s, float precision, hold predictor, specialised implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1607.22    1301.25  1.235    3752.49    2976.81     3/2    6160.91     1.00   1.00  fast9x1
prediction           12     843.00     359.49  2.345    1245.19    2681.86     5/1    5343.68     1.91   0.16  fast9x2
modified              6     812.23     326.60  2.487    1328.11    2628.02     5/3    4732.79     1.98   0.33  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1513.25    1301.25  1.163    4529.85    2965.75     3/2    5992.25     1.00   1.00  fast9x1
prediction           12     380.73     364.28  1.045    1509.08    2335.26       -          -     3.97   0.33  fast9x2
modified              6     406.05     326.60  1.243    1612.43    2075.97     8/1    4675.12     3.73   0.62  fast9x1

host I/O (host-fed period - free-running period): sequential 93.97 prediction 462.27 modified 406.18
