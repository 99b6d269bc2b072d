$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --feeding free_running --budget 200 --jobs 2 --seed 1 | awk 'NR <= 3 || /[*]$/ || /^best/'
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 300 candidates exceeds the budget of 200 runs, so a seeded local search (seed 1) simulated 200 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs start   buffering     period    latency    formula  ratio      bound  front
    1 a.T0    single       2478.40    9335.70     214.90 11.533    2175.30  *
    2 a.T0    single       1206.16    4542.65     287.30  4.198    1087.65  *
    3 a.T0    single        829.58    3250.63     287.30  2.888     725.10  *
    4 a.T0    double        666.10    2459.03     209.90  3.173     572.45  *
    6 a.T0    double        465.82    1638.40     209.90  2.219     362.55  *
    7 a.T5    double        444.59    1576.75     209.90  2.118     362.55  *
    8 a.T0    double        442.85    1535.90     209.90  2.110     362.55  *
    9 a.T0    double        424.94    1741.60     209.90  2.024     362.55  *
   11 a.T5    single        404.67    1347.27     389.86  1.038     362.55  *
   12 a.T0    double        309.03    1304.28     209.90  1.472     209.90  *
best: 12 processors from a.T0, double-buffered: period 309.03, latency 1304.28; lowest bound of the candidates run 209.90 (best period / bound 1.472)
