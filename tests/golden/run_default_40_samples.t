$ tsim run configs/experiments/fast9_puma560.json --samples 40 | sed -n 3,15p
host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2751.50    2439.90  1.128    6647.99    5030.73     3/2   10723.28     1.00   1.00  fast9x1
prediction           12     855.25     415.16  2.060    1488.21    3842.36     4/2    5661.85     3.22   0.27  fast9x2
modified              6     833.29     406.65  2.049    1575.48    3714.79       -          -     3.30   0.55  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2656.40    2439.90  1.089    8177.82    5150.90     1/2    5150.90     1.00   1.00  fast9x1
prediction           12     445.50     414.21  1.076    1751.38    3467.11     7/1    5455.96     5.96   0.50  fast9x2
modified              6     494.84     406.65  1.217    1541.62    3194.53       -          -     5.37   0.89  fast9x1

host I/O (host-fed period - free-running period): sequential 95.10 prediction 409.75 modified 338.46
