$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --feeding free_running --budget 200 --jobs 2 --seed 1
fast9_puma560: prediction on fast9x2, free_running, objective period (times in microseconds)
exhaustive search: the 24 candidates of the design space are within the budget of 200 runs, so every one is simulated
procs buffering     period    latency    formula  ratio      bound  front
    1 single       1404.20    5180.97     169.40  8.289    1112.20  *
    1 double       1404.20    5180.97     164.40  8.541    1112.20
    2 single        750.40    3336.23     241.60  3.106     588.45  *
    2 double        756.40    3519.51     164.40  4.601     588.45
    3 single        635.59    2635.93     226.65  2.804     495.00  *
    3 double        651.10    2844.83     164.40  3.960     495.00
    4 single        506.71    2241.48     247.70  2.046     394.75  *
    4 double        530.46    2294.47     164.40  3.227     394.75
    5 single      deadlock
    5 double        440.57    1961.28     164.40  2.680     330.60  *
    6 single      deadlock
    6 double        363.24    1498.24     164.40  2.209     280.35  *
    7 single        389.51    1469.89     255.52  1.524     280.35
    7 double        365.89    1461.59     164.40  2.226     280.35
    8 single        343.76    1196.37     265.27  1.296     278.80  *
    8 double        359.01    1462.54     164.40  2.184     278.80
    9 single        389.51    1485.83     255.52  1.524     280.35
    9 double        368.40    1508.21     164.40  2.241     280.35
   10 single        319.94    1276.88     264.98  1.207     242.35
   10 double        300.06    1243.93     164.40  1.825     214.65  *
   11 single        357.81    1396.03     322.31  1.110     242.35
   11 double        229.67     939.99     200.84  1.144     164.40  *
   12 single        358.93    1404.09     341.83  1.050     242.35
   12 double        222.54    1041.24     192.04  1.159     164.40  *
best: 12 processors, double-buffered: period 222.54, latency 1041.24; lowest bound of the candidates run 164.40 (best period / bound 1.354)
