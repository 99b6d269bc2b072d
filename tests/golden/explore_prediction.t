$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --jobs 2
fast9_puma560: prediction on fast9x2, free_running, 24 candidates, exhaustive search (times in microseconds)
procs buffering     period    latency      bound  front
    1 single       1404.20    5180.97    1112.20  *
    1 double       1404.20    5180.97    1112.20
    2 single        750.40    3336.23     588.45  *
    2 double        756.40    3519.51     588.45
    3 single        635.59    2635.93     495.00  *
    3 double        651.10    2844.83     495.00
    4 single        506.71    2241.48     394.75  *
    4 double        530.46    2294.47     394.75
    5 single      deadlock
    5 double        440.57    1961.28     330.60  *
    6 single      deadlock
    6 double        363.24    1498.24     280.35  *
    7 single        389.51    1469.89     280.35
    7 double        365.89    1461.59     280.35
    8 single        343.76    1196.37     278.80  *
    8 double        359.01    1462.54     278.80
    9 single        389.51    1485.83     280.35
    9 double        368.40    1508.21     280.35
   10 single        319.94    1276.88     242.35
   10 double        300.06    1243.93     214.65  *
   11 single        357.81    1396.03     242.35
   11 double        229.67     939.99     164.40  *
   12 single        358.93    1404.09     242.35
   12 double        222.54    1041.24     164.40  *
