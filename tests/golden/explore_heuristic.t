$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --budget 8 --seed 1
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 872 candidates (P = 1..12 processors from every start, single or double buffering, F or B tasks of a shared processor at high priority, 1..2 boards) exceeds the budget of 8 runs, so a seeded local search (seed 1) simulated 8 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs boards start   buffering high     period    latency    formula  ratio      bound  front
   11 a+b    a.T0    single    -        449.75    1665.77     414.21  1.086     406.65
   11 a+b    a.T0    single    F        466.12    1909.49     415.16  1.123     406.65
   11 a+b    a.T0    single    B        434.23    1759.14     414.21  1.048     406.65  *
   11 a+b    a.T0    double    -        451.43    1864.37     234.25  1.927     406.65
   11 a+b    a.T0    double    F        451.20    2215.29     234.25  1.926     406.65
   11 a+b    a.T0    double    B        452.32    1629.09     234.25  1.931     406.65
   12 a+b    a.T0    single    -        445.39    1548.01     414.21  1.075     312.20
   12 a+b    a.T0    double    -        334.83    1389.11     234.25  1.429     234.25  *
best: 12 processors from a.T0 on boards a+b, double-buffered, high priority: none: period 334.83, latency 1389.11; lowest bound of the candidates run 234.25 (best period / bound 1.429)
