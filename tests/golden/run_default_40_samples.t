$ tsim run configs/experiments/fast9_puma560.json --samples 40 | sed -n 3,15p
host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2751.50    2439.90  1.128    6647.99    5030.73     3/2   10723.28     1.00   1.00  fast9x1
prediction           12     991.37     428.36  2.314    1749.46    4406.30     3/1    5824.96     2.78   0.23  fast9x2
modified              6     833.29     406.65  2.049    1575.48    3714.79       -          -     3.30   0.55  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2656.40    2439.90  1.089    8177.82    5150.90     1/2    5150.90     1.00   1.00  fast9x1
prediction           12     452.00     415.01  1.089    1207.05    3992.55     6/1    5901.30     5.88   0.49  fast9x2
modified              6     494.84     406.65  1.217    1541.62    3194.53       -          -     5.37   0.89  fast9x1

host I/O (host-fed period - free-running period): sequential 95.10 prediction 539.37 modified 338.46
