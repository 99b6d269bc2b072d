$ tsim run configs/experiments/fast9_puma560.json
fast9_puma560: 6 joints, 20 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2751.50    2439.90  1.128    6647.99    5030.73     3/2   10723.28     1.00   1.00  fast9x1
prediction           12     991.37     428.36  2.314    1749.46    4406.30     3/1    5824.96     2.78   0.23  fast9x2
modified              6     825.81     406.65  2.031    1614.15    3714.79       -          -     3.33   0.56  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2656.40    2439.90  1.089    8177.82    5150.90     1/2    5150.90     1.00   1.00  fast9x1
prediction           12     451.89     414.62  1.090    1205.21    3992.55     6/1    5901.30     5.88   0.49  fast9x2
modified              6     490.96     406.65  1.207    1741.17    3194.53       -          -     5.41   0.90  fast9x1

host I/O (host-fed period - free-running period): sequential 95.10 prediction 539.47 modified 334.86

sequential, host_fed (steady window: samples [10, 16); formula sum over i of t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1    234.25    172.40      4.25      3.35      2.55      2.15    106.29     51.44
    2    234.25    172.40      4.25      3.35      2.55      2.15    207.17     51.44
    3    234.25    172.40      4.25      3.35      2.55      3.85    308.05     51.44
    4    234.25    172.40      4.25      3.35      2.55      2.15    408.93     51.44
    5    234.25    172.40      4.25      3.35      2.55      3.85    509.81     51.44
    6    234.25    172.40         -      3.35         -         -    609.74     51.44
  period - formula = 311.60 on a.T0: CPU sharing 0.00 + channel instructions 152.45 + forwarding 66.90 + I/O 12.00 + scheduling 80.25 + waiting 0.00
  CPU utilisation: a.T0 100%
  link utilisation: a.T0.0 out 1% host out 2%
  tau (last sample): -10.9867 22.2412 0.117883 -0.0196324 -0.00827061 -0.00209664

sequential, free_running (steady window: samples [10, 16); formula sum over i of t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B    src->F   B->sink
    1    234.25    172.40      4.25      3.35      2.55      2.15      1.25      4.80
    2    234.25    172.40      4.25      3.35      2.55      2.15      1.25     12.30
    3    234.25    172.40      4.25      3.35      2.55      2.15      1.25     12.30
    4    234.25    172.40      4.25      3.35      2.55      2.15      1.25     12.30
    5    234.25    172.40      4.25      3.35      2.55      2.15      1.25     11.55
    6    234.25    172.40         -      3.35         -         -      1.25    176.90
  period - formula = 216.50 on a.T0: CPU sharing 0.00 + channel instructions 152.75 + forwarding 0.00 + I/O 12.00 + scheduling 51.75 + waiting 0.00
  CPU utilisation: a.T0 100%
  link utilisation:
  tau (last sample): -10.9867 22.2412 0.117883 -0.0196324 -0.00827061 -0.00209664

prediction, host_fed (steady window: samples [10, 18); formula t(F_i)+t(F_i->F_i+1) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1    234.25    172.40    194.11    156.62     97.91     48.88    106.84     62.46
    2    234.25    172.40    193.30    160.97     98.31     43.95    239.97     84.50
    3    234.25    172.40    186.32    149.15     97.91     43.95    372.88    106.54
    4    234.25    172.40    183.78    160.06     97.91     43.95    516.51    128.58
    5    234.25    172.40    180.91    153.29      2.55     43.00    664.29    150.62
    6    234.25    172.40         -     56.68         -         -    783.87    386.37
  period - formula = 563.01 on a.T0: CPU sharing 0.00 + channel instructions 5.55 + forwarding 150.80 + I/O 2.25 + scheduling 58.50 + waiting 345.91
  CPU utilisation: a.T0 46% a.T1 40% a.T2 47% a.T3 38% a.T4 43% a.T5 35% a.T6 40% a.T7 31% a.T8 36% b.T0 28% b.T1 31% b.T2 20%
  link utilisation: a.T0.0 out 3% a.T0.2 out 15% a.T1.1 out 5% a.T1.2 out 12% a.T2.1 out 10% a.T2.2 out 15% a.T3.1 out 8% a.T3.2 out 11% a.T4.1 out 9% a.T4.2 out 14% a.T5.1 out 7% a.T5.2 out 10% a.T6.1 out 9% a.T6.2 out 13% a.T7.1 out 7% a.T7.2 out 9% a.T8.1 out 8% a.T8.2 out 13% b.T0.1 out 6% b.T0.2 out 8% b.T1.1 out 7% b.T1.2 out 5% b.T2.1 out 4% host out 5%
  tau (last sample): -10.5412 22.9057 0.195619 -0.0195667 -0.00723804 -0.00203354

prediction, free_running (steady window: samples [10, 17); formula t(F_i)+t(F_i->F_i+1) at i = 4)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B    src->F   B->sink
    1    234.25    172.40     35.94      3.35     98.36     43.00      1.25      1.80
    2    234.25    172.40    179.97    151.54     98.36     43.00      1.25      1.80
    3    234.25    172.40    180.17    150.59     98.36     43.00      1.25      1.80
    4    234.25    172.40    180.37    152.55     98.36     43.00      1.25      1.80
    5    234.25    172.40    179.96    152.34      2.55     43.00      1.25      1.80
    6    234.25    172.40         -     56.68         -         -      1.25      1.80
  period - formula = 37.27 on a.T6: CPU sharing 0.00 + channel instructions 10.30 + forwarding 41.47 + I/O 1.00 + scheduling 21.21 + waiting -36.71
  CPU utilisation: a.T0 59% a.T1 51% a.T2 68% a.T3 54% a.T4 68% a.T5 54% a.T6 68% a.T7 54% a.T8 68% b.T0 54% b.T1 63% b.T2 43%
  link utilisation: a.T0.2 out 20% a.T1.1 out 4% a.T1.2 out 14% a.T2.1 out 13% a.T2.2 out 21% a.T3.1 out 10% a.T3.2 out 14% a.T4.1 out 13% a.T4.2 out 21% a.T5.1 out 10% a.T5.2 out 14% a.T6.1 out 13% a.T6.2 out 21% a.T7.1 out 10% a.T7.2 out 14% a.T8.1 out 13% a.T8.2 out 21% b.T0.1 out 10% b.T0.2 out 14% b.T1.1 out 13% b.T1.2 out 9% b.T2.1 out 7%
  tau (last sample): -10.5412 22.9057 0.195619 -0.0195667 -0.00723804 -0.00203354

modified, host_fed (steady window: samples [10, 18); formula t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1    234.25    172.40     94.61      4.10     51.19     45.42    107.06     51.44
    2    234.25    172.40     97.12      9.70     51.19     43.95    224.90     62.46
    3    234.25    172.40     93.53     13.85     51.17     43.95    341.18     73.48
    4    234.25    172.40     93.53      3.35     51.39     43.20    458.24     84.50
    5    234.25    172.40     93.53     10.45     51.17     44.15    582.02    137.92
    6    234.25    172.40         -      9.70         -         -    691.24    107.17
  period - formula = 419.16 on a.T0: CPU sharing 0.00 + channel instructions 16.48 + forwarding 146.78 + I/O 2.25 + scheduling 62.91 + waiting 190.76
  CPU utilisation: a.T0 76% a.T1 79% a.T2 74% a.T3 70% a.T4 67% a.T5 58%
  link utilisation: a.T0.0 out 4% a.T0.2 out 14% a.T1.1 out 12% a.T1.2 out 13% a.T2.1 out 11% a.T2.2 out 12% a.T3.1 out 10% a.T3.2 out 11% a.T4.1 out 10% a.T4.2 out 10% a.T5.1 out 9% host out 6%
  tau (last sample): -10.5876 22.7144 0.185944 -0.0198885 -0.00736553 -0.00206368

modified, free_running (steady window: samples [10, 18); formula t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B    src->F   B->sink
    1    234.25    172.40     77.00      3.35      2.55     43.20      1.25      1.80
    2    234.25    172.40     77.40      9.70     51.37     43.60      1.25      2.55
    3    234.25    172.40     77.40      9.70     51.37     43.60      1.25      2.55
    4    234.25    172.40     78.83      9.70     51.37     45.16      1.25      2.55
    5    234.25    172.40     89.06      3.35      2.55     42.65      1.25      2.55
    6    234.25    172.40         -      3.35         -         -      1.25      2.55
  period - formula = 84.31 on a.T0: CPU sharing 0.00 + channel instructions 18.89 + forwarding 13.49 + I/O 2.25 + scheduling 12.66 + waiting 37.03
  CPU utilisation: a.T0 97% a.T1 99% a.T2 98% a.T3 97% a.T4 97% a.T5 91%
  link utilisation: a.T0.2 out 13% a.T1.1 out 13% a.T1.2 out 13% a.T2.1 out 13% a.T2.2 out 13% a.T3.1 out 13% a.T3.2 out 13% a.T4.1 out 13% a.T4.2 out 13% a.T5.1 out 13%
  tau (last sample): -10.5876 22.7144 0.185944 -0.0198885 -0.00736553 -0.00206368
