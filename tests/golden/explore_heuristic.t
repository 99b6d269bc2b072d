$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --budget 8 --seed 1
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 300 candidates exceeds the budget of 8 runs, so a seeded local search (seed 1) simulated 8 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs start   buffering     period    latency    formula  ratio      bound  front
   11 a.T0    single        449.75    1665.77     414.21  1.086     406.65  *
   11 a.T0    double        451.43    1864.37     234.25  1.927     406.65
   11 a.T1    single        449.75    1656.86     414.21  1.086     406.65
   11 a.T1    double        451.43    1860.67     234.25  1.927     406.65
   12 a.T0    single        445.39    1548.01     414.21  1.075     312.20
   12 a.T0    double        334.83    1389.11     234.25  1.429     234.25  *
   12 a.T1    single        437.73    1548.42     420.38  1.041     312.20
   12 a.T1    double        338.06    1383.78     234.25  1.443     234.25
best: 12 processors from a.T0, double-buffered: period 334.83, latency 1389.11; lowest bound of the candidates run 234.25 (best period / bound 1.429)
