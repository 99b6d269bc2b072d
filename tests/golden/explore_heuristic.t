$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --budget 8 --seed 1
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
heuristic search: the design space of 2092 candidates (P = 1..12 processors from every start, folded or split (F tasks on P_F processors, then B tasks on the next P_B), or wrapped (B_1..B_j, F_1..F_N, B_N..B_j+1), single or double buffering, F or B tasks of a shared processor at high priority, F or B tasks of a shared processor spawned first, 1..2 boards) exceeds the budget of 8 runs, so a seeded local search (seed 1) simulated 8 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks
procs layout     boards start   buffering high first     period    latency    formula  ratio      bound  front
   11 folded     a+b    a.T0    single    -    F         408.41    1472.43     389.86  1.048     362.55
   11 folded     a+b    a.T0    single    F    F         422.02    1681.81     389.86  1.082     362.55
   11 folded     a+b    a.T0    single    B    F         441.63    1590.52     389.86  1.133     362.55
   11 folded     a+b    a.T0    single    -    B         408.41    1472.43     389.86  1.048     362.55
   11 folded     a+b    a.T0    double    -    F         406.45    1542.04     209.90  1.936     362.55
   11 folded     a+b    a.T0    double    F    F         405.12    1935.48     209.90  1.930     362.55  *
   12 folded     a+b    a.T0    single    -    F         420.21    1462.66     389.86  1.078     287.85
   12 folded     a+b    a.T0    double    -    F         307.73    1261.62     209.90  1.466     209.90  *
best: 12 processors, climbed in 2 moves from the candidate of 12 processors from a.T0 on boards a+b, layout folded, double-buffered, high priority: none, spawned first: F: period 293.24, latency 1102.78, placement F1 a.T1, F2 a.T2, F3 a.T4, F4 a.T6, F5 a.T8, F6 b.T0, B1 a.T0, B2 a.T3, B3 a.T5, B4 a.T7, B5 b.T1, B6 b.T2; lowest bound of the placements run 209.90 (best period / bound 1.397)
climb: 1000 placements simulated in 4 climbs from the best candidates; the best above reached in 2 moves from its start
