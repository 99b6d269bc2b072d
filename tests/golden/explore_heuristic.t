$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --budget 8 --seed 1
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 300 candidates exceeds the budget of 8 runs, so a seeded local search (seed 1) simulated 8 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs start   buffering     period    latency    formula  ratio      bound  front
   11 a.T0    single        429.61    1429.62     389.86  1.102     362.55
   11 a.T0    double        407.32    1607.63     209.90  1.941     362.55  *
   11 a.T1    single        429.61    1390.98     389.86  1.102     362.55
   11 a.T1    double        407.32    1603.34     209.90  1.941     362.55
   12 a.T0    single        421.04    1456.03     389.86  1.080     287.85
   12 a.T0    double        309.03    1304.28     209.90  1.472     209.90  *
   12 a.T1    single        426.92    1463.25     409.67  1.042     287.85
   12 a.T1    double        315.06    1293.83     209.90  1.501     209.90
best: 12 processors from a.T0, double-buffered: period 309.03, latency 1304.28; lowest bound of the candidates run 209.90 (best period / bound 1.472)
