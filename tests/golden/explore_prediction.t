$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --feeding free_running --budget 200 --jobs 2 --seed 1 | awk 'NR <= 3 || /[*]$/ || /^best/'
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 1158 candidates (P = 1..12 processors from every start, single or double buffering, F or B tasks of a shared processor at high priority, F or B tasks of a shared processor spawned first, 1..2 boards) exceeds the budget of 200 runs, so a seeded local search (seed 1) simulated 200 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs boards start   buffering high first     period    latency    formula  ratio      bound  front
    1 a      a.T0    single    F    F        2473.90    9437.77     224.40 11.025    2175.30  *
    2 a      a.T0    single    -    F        1206.16    4542.65     287.30  4.198    1087.65  *
    3 a      a.T0    single    -    F         829.58    3250.63     287.30  2.888     725.10  *
    4 a      a.T0    double    F    F         665.25    3161.78     209.90  3.169     572.45  *
    5 a      a.T0    single    F    F         653.88    3100.26     314.48  2.079     572.45  *
    6 a      a.T0    double    F    F         460.01    2254.30     209.90  2.192     362.55  *
    7 a      a.T0    double    B    F         437.21    1586.40     209.90  2.083     362.55  *
    9 a      a.T0    double    -    F         424.94    1741.60     209.90  2.024     362.55  *
   10 a+b    a.T0    double    F    F         407.10    2035.91     209.90  1.939     362.55  *
   11 a+b    a.T0    double    B    F         406.73    1427.92     209.90  1.938     362.55  *
   12 a+b    a.T0    double    -    F         309.03    1304.28     209.90  1.472     209.90  *
best: 12 processors from a.T0 on boards a+b, double-buffered, high priority: none, spawned first: F: period 309.03, latency 1304.28; lowest bound of the candidates run 209.90 (best period / bound 1.472)
