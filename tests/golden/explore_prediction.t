$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --feeding free_running --budget 200 --jobs 2 --seed 1 | awk 'NR <= 3 || /[*]$/ || /^best/'
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 300 candidates exceeds the budget of 200 runs, so a seeded local search (seed 1) simulated 200 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs start   buffering     period    latency    formula  ratio      bound  front
    1 a.T0    single       2743.00   10330.25     239.25 11.465    2439.90  *
    2 a.T0    single       1381.28    4970.94     311.25  4.438    1219.95  *
    3 a.T0    double        925.27    3845.64     234.25  3.950     813.30  *
    4 a.T0    double        734.55    2875.63     234.25  3.136     640.90  *
    6 a.T0    double        504.83    1721.07     234.25  2.155     406.65  *
    7 a.T5    double        504.75    1822.62     234.25  2.155     406.65  *
    8 a.T7    single        486.73    1613.53     334.83  1.454     406.65  *
    9 a.T8    double        480.53    1891.99     234.25  2.051     406.65  *
   10 a.T0    double        473.56    1838.57     234.25  2.022     406.65  *
   11 a.T0    single        449.75    1665.77     414.21  1.086     406.65  *
   12 a.T0    double        334.83    1389.11     234.25  1.429     234.25  *
best: 12 processors from a.T0, double-buffered: period 334.83, latency 1389.11; lowest bound of the candidates run 234.25 (best period / bound 1.429)
