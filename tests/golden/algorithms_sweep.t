$ python3 tools/compare_algorithms.py sweep configs/sweeps/algorithms.json
algorithms: the Lagrangian (lagrange) against Newton-Euler (newton_euler) on generated arms of N = 2..12 general links, fast9x3, 132 rows

period, lagrange / newton_euler (* within 25%: at most 1.25 times)
    host fed                         free running
  N sequential prediction   modified  sequential prediction   modified
  2      1.86       1.64       1.98        1.99       1.81       2.19
  3      1.90       1.08*      1.75        1.96       1.88       2.19
  4      1.86       1.29       1.27        1.95       1.80       2.21
  5      1.89       1.26       1.11*       1.95       1.75       2.21
  6      1.89       1.15*      1.13*       1.95       1.80       2.11
  7      1.89       1.09*      1.13*       1.95       1.82       2.08
  8      1.88       1.06*      1.06*       1.95       1.82       2.08
  9      1.88       1.26       1.15*       1.95       1.82       2.08
 10      1.87       1.02*      1.04*       1.95       1.82       2.08
 11      1.87       1.08*      1.04*       1.95       1.82       2.08
 12      1.87       1.10*      1.05*       1.95       1.82       2.08
within 25% (period): host fed prediction at N = 3, 6-8, 10-12; host fed modified at N = 5-12; nowhere else

latency, lagrange / newton_euler (* within 25%: at most 1.25 times)
    host fed                         free running
  N sequential prediction   modified  sequential prediction   modified
  2      1.69       2.58       2.07        1.78       3.67       2.16
  3      1.71       2.91       2.80        1.78       4.66       2.17
  4      1.76       3.53       2.06        1.79       3.42       2.09
  5      1.80       3.66       1.81        1.88       4.44       2.00
  6      1.84       3.76       1.45        1.92       2.81       1.94
  7      1.88       4.05       1.39        1.94       2.85       2.00
  8      1.86       4.06       1.34        1.95       2.99       2.09
  9      1.88       4.81       1.34        1.96       2.83       2.18
 10      1.89       3.72       1.26        1.97       2.69       2.27
 11      1.97       5.22       1.24*       1.98       2.58       2.38
 12      1.96       5.45       1.23*       1.99       2.52       2.45
within 25% (latency): host fed modified at N = 11-12; nowhere else

host fed = free running + host I/O (us): each algorithm's (L lagrange, NE newton_euler) free-running period and its host I/O, the host-fed period minus the free-running one
    prediction                              modified
  N    L free    L host   NE free   NE host     L free    L host   NE free   NE host
  2    314.40     62.37    173.47     56.64     442.98     56.44    201.95     50.51
  3    325.35     71.35    173.03    195.90     466.90    176.11    212.95    154.80
  4    325.35    303.86    181.20    306.48     471.63    126.21    212.95    259.50
  5    325.60    443.13    185.62    426.11     471.02    186.49    212.95    381.40
  6    420.21    413.97    232.81    493.39     448.40    351.73    212.95    495.36
  7    420.21    530.85    231.06    642.32     441.99    517.31    212.95    636.24
  8    420.21    625.19    231.06    756.51     441.99    569.87    212.95    741.36
  9    420.21    970.93    231.06    869.21     441.99    782.68    212.95    852.92
 10    420.21    830.47    231.06    999.74     441.99    781.27    212.95    968.04
 11    420.21   1053.03    231.06   1128.20     441.99    916.30    212.95   1088.33
 12    420.21   1198.63    231.06   1234.06     441.99   1045.17    212.95   1203.02

terms of the period (us): period = compute + transfer + the breakdown of `tsim run` on the critical processor
(compute: the task times in the formula; transfer: t(F->F) in the prediction version's); host I/O = host-fed period - free-running period
  N version     feeding       algorithm       period  compute transfer channel forward     I/O   sched    wait   share host I/O
  2 sequential  host_fed      lagrange        803.50   725.10     0.00   37.85   16.30    4.00   20.25    0.00    0.00    25.20
  2 sequential  host_fed      newton_euler    431.17   358.50     0.00   25.80   16.30    4.00   18.00    8.57    0.00    39.27
  2 sequential  free_running  lagrange        778.30   725.10     0.00   37.95    0.00    4.00   11.25    0.00    0.00        -
  2 sequential  free_running  newton_euler    391.89   358.50     0.00   25.31    0.00    4.09    8.72   -4.73    0.00        -
  2 prediction  host_fed      lagrange        376.77   209.90   116.57    5.75   35.25    2.00   21.00  -13.70    0.00    62.37
  2 prediction  host_fed      newton_euler    230.12   141.40    40.72    5.75   32.85    2.00   21.00  -13.60    0.00    56.64
  2 prediction  free_running  lagrange        314.40   209.90   100.87    5.70    0.00    1.00    3.00   -6.07    0.00        -
  2 prediction  free_running  newton_euler    173.47   141.40    29.07    5.70    0.00    1.00    3.00   -6.70    0.00        -
  2 modified    host_fed      lagrange        499.42   362.55     0.00   17.50   46.00    2.00   28.50   42.86    0.00    56.44
  2 modified    host_fed      newton_euler    252.46   179.25     0.00   12.75   35.40    2.00   23.25   -0.19    0.00    50.51
  2 modified    free_running  lagrange        442.98   362.55     0.00   17.50   13.65    2.00   11.25   36.02    0.00        -
  2 modified    free_running  newton_euler    201.95   179.25     0.00   12.75    1.95    2.00    6.00    0.00    0.00        -
  6 sequential  host_fed      lagrange       2481.27  2175.30     0.00  152.45   66.90   12.00   74.62    0.00    0.00    93.97
  6 sequential  host_fed      newton_euler   1314.48  1075.50     0.00   98.08   66.90   12.12   61.88    0.00    0.00    92.48
  6 sequential  free_running  lagrange       2387.30  2175.30     0.00  152.75    0.00   12.00   47.25    0.00    0.00        -
  6 sequential  free_running  newton_euler   1222.00  1075.50     0.00   98.50    0.00   12.00   36.00    0.00    0.00        -
  6 prediction  host_fed      lagrange        834.18   209.90   180.91   13.30   68.45    2.25   36.75  322.62    0.00   413.97
  6 prediction  host_fed      newton_euler    726.20   141.40    64.15    8.65   54.30    2.25   32.25  423.19    0.00   493.39
  6 prediction  free_running  lagrange        420.21   209.90   179.96   13.55   32.95    1.00   19.50  -36.65    0.00        -
  6 prediction  free_running  newton_euler    232.81   141.40    62.92    8.90   21.20    1.00   15.00  -17.61    0.00        -
  6 modified    host_fed      lagrange        800.13   362.55     0.00   15.70  147.55    2.25   62.81  209.27    0.00   351.73
  6 modified    host_fed      newton_euler    708.30   179.25     0.00   11.95  135.95    2.25   60.00  318.91    0.00   495.36
  6 modified    free_running  lagrange        448.40   362.55     0.00   18.36   13.77    2.25   11.81   39.65    0.00        -
  6 modified    free_running  newton_euler    212.95   179.25     0.00   12.75    1.95    2.00    6.00   11.00    0.00        -
 12 sequential  host_fed      lagrange       5043.88  4350.60     0.00  324.35  187.80   24.00  157.12    0.00    0.00   243.07
 12 sequential  host_fed      newton_euler   2696.35  2151.00     0.00  206.42  187.80   24.38  126.75    0.00    0.00   237.45
 12 sequential  free_running  lagrange       4800.80  4350.60     0.00  324.95    0.00   24.00  101.25    0.00    0.00        -
 12 sequential  free_running  newton_euler   2458.90  2151.00     0.00  207.40    0.00   24.00   76.50    0.00    0.00        -
 12 prediction  host_fed      lagrange       1618.84   209.90   195.65   13.25   26.80    2.25   15.75 1155.24    0.00  1198.63
 12 prediction  host_fed      newton_euler   1465.12   141.40    74.09    8.65  231.30    2.25   85.50  921.93    0.00  1234.06
 12 prediction  free_running  lagrange        420.21   209.90   192.49   13.09   16.94    1.00   11.72  -24.94    0.00        -
 12 prediction  free_running  newton_euler    231.06   141.40    62.94    8.05   14.40    1.00   10.50   -7.23    0.00        -
 12 modified    host_fed      lagrange       1487.16   362.55     0.00   15.70  387.53    2.25  115.12  604.00    0.00  1045.17
 12 modified    host_fed      newton_euler   1415.97   179.25     0.00   11.95  375.95    2.25  114.75  731.82    0.00  1203.02
 12 modified    free_running  lagrange        441.99   362.55     0.00   17.50   13.65    2.00   11.25   35.04    0.00        -
 12 modified    free_running  newton_euler    212.95   179.25     0.00   13.02    1.95    2.00    6.09   10.64    0.00        -
