$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --feeding free_running --budget 200 --jobs 2 --seed 1 | awk 'NR <= 3 || /[*]$/ || /^best/'
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 300 candidates exceeds the budget of 200 runs, so a seeded local search (seed 1) simulated 200 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs start   buffering     period    latency    formula  ratio      bound  front
    1 a.T0    single       1404.20    5180.97     169.40  8.289    1112.20  *
    2 a.T0    single        750.40    3336.23     241.60  3.106     588.45  *
    3 a.T0    single        635.59    2635.93     226.65  2.804     495.00  *
    4 a.T0    single        506.71    2241.48     247.70  2.046     394.75  *
    5 a.T0    double        440.57    1961.28     164.40  2.680     330.60  *
    6 a.T0    double        363.24    1498.24     164.40  2.209     280.35  *
    8 a.T0    single        343.76    1196.37     265.27  1.296     278.80  *
   10 a.T6    single        293.97    1039.06     287.08  1.024     242.35  *
   11 a.T1    double        222.41     874.82     189.66  1.173     164.40  *
best: 11 processors from a.T1, double-buffered: period 222.41, latency 874.82; lowest bound of the candidates run 164.40 (best period / bound 1.353)
