$ python3 tools/compare_algorithms.py best configs/experiments/fast9_puma560.json
configs/experiments/fast9_puma560.json: the best period that `tsim explore` finds (its default search, budget 200, seed 1, climb 1000: exhaustive in 8 of the 36 searches, a seeded local search in the others) per algorithm, version and feeding, the variant's platform fast9xN; times in microseconds, (P) the best's processors
                            1 board                         2 boards                        3 boards
version     feeding            lagrange newton_euler  L/NE     lagrange newton_euler  L/NE     lagrange newton_euler  L/NE
sequential  host_fed        1570.65 (8)   778.18 (5)  2.02  1579.76 (8)   827.86 (8)  1.91  1621.93 (7)   827.86 (8)  1.96
sequential  free_running    1420.43 (7)   642.35 (5)  2.21  1420.43 (7)   642.35 (5)  2.21  1420.43 (7)   642.35 (5)  2.21
prediction  host_fed         577.32 (8)   505.80 (5)  1.14   562.51 (9)   493.14 (9)  1.14   562.51 (9)   493.14 (9)  1.14
prediction  free_running     368.25 (8)   151.45 (9)  2.43  290.27 (12)   151.45 (9)  1.92  290.27 (12)   151.45 (9)  1.92
modified    host_fed         553.45 (8)   537.37 (4)  1.03   553.45 (8)   537.37 (4)  1.03   553.45 (8)   537.37 (4)  1.03
modified    free_running     400.76 (7)   201.95 (6)  1.98   435.17 (7)   201.95 (6)  2.15   435.17 (7)   185.51 (8)  2.35
