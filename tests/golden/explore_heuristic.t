$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --budget 8 --seed 1
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 24 candidates exceeds the budget of 8 runs, so a seeded local search (seed 1) simulated 8 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs buffering     period    latency    formula  ratio      bound  front
    9 single        389.51    1485.83     255.52  1.524     280.35
    9 double        368.40    1508.21     164.40  2.241     280.35  *
   10 single        319.94    1276.88     264.98  1.207     242.35
   10 double        300.06    1243.93     164.40  1.825     214.65  *
   11 single        357.81    1396.03     322.31  1.110     242.35
   11 double        229.67     939.99     200.84  1.144     164.40  *
   12 single        358.93    1404.09     341.83  1.050     242.35
   12 double        222.54    1041.24     192.04  1.159     164.40  *
best: 12 processors, double-buffered: period 222.54, latency 1041.24; lowest bound of the candidates run 164.40 (best period / bound 1.354)
