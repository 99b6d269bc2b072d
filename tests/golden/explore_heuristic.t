$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --budget 8 --seed 1
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 300 candidates exceeds the budget of 8 runs, so a seeded local search (seed 1) simulated 8 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs start   buffering     period    latency    formula  ratio      bound  front
   11 a.T0    single        357.81    1396.03     322.31  1.110     242.35
   11 a.T0    double        229.67     939.99     200.84  1.144     164.40
   11 a.T1    single        358.93    1427.76     341.83  1.050     242.35
   11 a.T1    double        222.41     874.82     189.66  1.173     164.40  *
   12 a.T0    single        358.93    1404.09     341.83  1.050     242.35
   12 a.T0    double        222.54    1041.24     192.04  1.159     164.40
   12 a.T1    single        346.69    1295.94     329.41  1.052     242.35
   12 a.T1    double        238.15    1119.45     182.78  1.303     164.40
best: 11 processors from a.T1, double-buffered: period 222.41, latency 874.82; lowest bound of the candidates run 164.40 (best period / bound 1.353)
