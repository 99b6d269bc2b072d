$ python3 tools/compare_algorithms.py best configs/experiments/fast9_puma560.json
configs/experiments/fast9_puma560.json: the best period that `tsim explore` finds (its default search, budget 200, seed 1, climb 1000: exhaustive in 8 of the 36 searches, a seeded local search in the others) per algorithm, version and feeding, the variant's platform fast9xN; times in microseconds, (P) the best's processors
                            1 board                         2 boards                        3 boards
version     feeding            lagrange newton_euler  L/NE     lagrange newton_euler  L/NE     lagrange newton_euler  L/NE
sequential  host_fed        1570.65 (8)   627.81 (9)  2.50  1579.76 (8)   627.81 (9)  2.52  1621.93 (7)   627.81 (9)  2.58
sequential  free_running    1420.43 (7)   642.35 (5)  2.21  1420.43 (7)   642.35 (5)  2.21  1420.43 (7)   642.35 (5)  2.21
prediction  host_fed         577.32 (8)   520.70 (4)  1.11   473.56 (9)   493.14 (9)  0.96   473.56 (9)   493.14 (9)  0.96
prediction  free_running     371.28 (8)   151.45 (9)  2.45  293.23 (12)   151.45 (9)  1.94  293.23 (12)   151.45 (9)  1.94
modified    host_fed         597.62 (7)   534.29 (5)  1.12   597.62 (7)   534.29 (5)  1.12   597.62 (7)   534.29 (5)  1.12
modified    free_running     383.56 (7)   201.95 (6)  1.90   427.55 (8)   201.95 (6)  2.12   408.53 (9)   182.78 (8)  2.24
