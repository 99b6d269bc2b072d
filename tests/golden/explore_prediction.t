$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --feeding free_running --budget 200 --jobs 2 --seed 1 | awk 'NR <= 3 || /[*]$/ || /^best/'
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 872 candidates (P = 1..12 processors from every start, single or double buffering, F or B tasks of a shared processor at high priority, 1..2 boards) exceeds the budget of 200 runs, so a seeded local search (seed 1) simulated 200 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs boards start   buffering high     period    latency    formula  ratio      bound  front
    1 a      a.T0    single    F       2738.50   10449.77     248.75 11.009    2439.90  *
    2 a      a.T0    single    F       1381.15    5490.11     311.65  4.432    1219.95  *
    3 a      a.T0    single    B        910.09    3045.33     311.25  2.924     813.30  *
    4 a      a.T0    double    F        733.70    3534.03     234.25  3.132     640.90  *
    5 a      a.T0    single    F        722.33    3453.18     338.83  2.132     640.90  *
    6 a      a.T0    double    F        504.62    2509.90     234.25  2.154     406.65  *
    8 a      a.T0    double    -        486.82    1669.32     234.25  2.078     406.65  *
    9 a      a.T0    double    F        485.91    2409.24     234.25  2.074     406.65  *
   10 a+b    a.T0    double    F        451.20    2311.05     234.25  1.926     406.65  *
   11 a+b    a.T0    single    B        434.23    1759.14     414.21  1.048     406.65  *
   12 a+b    a.T0    double    -        334.83    1389.11     234.25  1.429     234.25  *
best: 12 processors from a.T0 on boards a+b, double-buffered, high priority: none: period 334.83, latency 1389.11; lowest bound of the candidates run 234.25 (best period / bound 1.429)
