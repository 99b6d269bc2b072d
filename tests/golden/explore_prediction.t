$ tsim explore configs/experiments/fast9_puma560.json --variant prediction --jobs 2
fast9_puma560: prediction on fast9x2, free_running, 24 candidates, exhaustive search (times in microseconds)
procs buffering     period    latency      bound  front
    1 single       2743.00   10330.25    2439.90  *
    1 double       2743.00   10330.25    2439.90
    2 single       1381.28    4970.94    1219.95  *
    2 double       1387.63    5102.34    1219.95
    3 single        960.54    3563.27     813.30
    3 double        925.27    3845.64     813.30  *
    4 single        755.40    2470.01     640.90
    4 double        734.55    2875.63     640.90  *
    5 single      deadlock
    5 double        734.74    3448.13     640.90
    6 single        508.66    1516.77     406.65
    6 double        504.83    1721.07     406.65  *
    7 single        518.87    1850.28     406.65
    7 double        528.49    1885.33     406.65
    8 single        491.76    1693.38     406.65
    8 double        486.82    1669.32     406.65  *
    9 single        504.37    1773.64     406.65
    9 double        487.71    1900.25     406.65
   10 single        506.82    1823.11     406.65
   10 double        473.56    1838.57     406.65  *
   11 single        449.75    1665.77     406.65  *
   11 double        451.43    1864.37     406.65
   12 single        445.39    1548.01     312.20
   12 double        334.83    1389.11     234.25  *
