$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --feeding free_running --budget 200 --jobs 2 --seed 1 | awk 'NR <= 3 || /[*]$/ || /^best/'
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 2092 candidates (P = 1..12 processors from every start, folded or split (F tasks on P_F processors, then B tasks on the next P_B), or wrapped (B_1..B_j, F_1..F_N, B_N..B_j+1), single or double buffering, F or B tasks of a shared processor at high priority, F or B tasks of a shared processor spawned first, 1..2 boards) exceeds the budget of 200 runs, so a seeded local search (seed 1) simulated 200 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs layout     boards start   buffering high first     period    latency    formula  ratio      bound  front
    6 folded     a      a.T0    double    F    F         460.46    2259.14     209.90  2.194     362.55  *
    7 folded     a      a.T0    double    -    F         454.54    1684.55     209.90  2.166     362.55  *
    8 folded     a      a.T0    double    -    F         442.23    1529.65     209.90  2.107     362.55  *
    9 split6+3   a      a.T0    double    -    F         377.38    1676.06     209.90  1.798     305.30  *
   12 wrap4      a+b    a.T0    double    -    F         297.52     995.65     209.90  1.417     209.90  *
best: 12 processors, climbed in 2 moves from the candidate of 12 processors from a.T0 on boards a+b, layout folded, double-buffered, high priority: none, spawned first: F: period 293.24, latency 1102.78, placement F1 a.T1, F2 a.T2, F3 a.T4, F4 a.T6, F5 a.T8, F6 b.T0, B1 a.T0, B2 a.T3, B3 a.T5, B4 a.T7, B5 b.T1, B6 b.T2; lowest bound of the placements run 209.90 (best period / bound 1.397)
