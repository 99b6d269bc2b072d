$ tsim run configs/experiments/fast9_puma560.json
fast9_puma560: 6 joints, 20 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2751.50    2439.90  1.128    6647.99    5030.73     3/2   10723.28     1.00   1.00  fast9x1
prediction           12     855.25     415.16  2.060    1488.21    3842.36     4/2    5661.85     3.22   0.27  fast9x2
modified              6     825.81     406.65  2.031    1614.15    3714.79       -          -     3.33   0.56  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2656.40    2439.90  1.089    8177.82    5150.90     1/2    5150.90     1.00   1.00  fast9x1
prediction           12     445.39     414.21  1.075    1548.01    3467.11     7/1    5455.96     5.96   0.50  fast9x2
modified              6     490.96     406.65  1.207    1741.17    3194.53       -          -     5.41   0.90  fast9x1

host I/O (host-fed period - free-running period): sequential 95.10 prediction 409.85 modified 334.86
C004 connections made for prediction: a.T0.3-a.T2.0 a.T2.3-a.T4.0 a.T4.3-a.T6.0 a.T6.3-a.T8.0 a.T1.0-a.T3.0 a.T3.3-a.T5.0 a.T5.3-a.T7.0 b.T0.3-b.T2.0

sequential, host_fed (steady window: samples [10, 16); formula sum over i of t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1    234.25    172.40      4.25      3.35      2.55      2.15    106.29     51.44
    2    234.25    172.40      4.25      3.35      2.55      2.15    207.17     51.44
    3    234.25    172.40      4.25      3.35      2.55      3.85    308.05     51.44
    4    234.25    172.40      4.25      3.35      2.55      2.15    408.93     51.44
    5    234.25    172.40      4.25      3.35      2.55      3.85    509.81     51.44
    6    234.25    172.40         -      3.35         -         -    609.74     51.44
  period 2751.50 against a lower bound of 2439.90 for this placement and buffering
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
  period 2656.40 against a lower bound of 2439.90 for this placement and buffering
  period - formula = 216.50 on a.T0: CPU sharing 0.00 + channel instructions 152.75 + forwarding 0.00 + I/O 12.00 + scheduling 51.75 + waiting 0.00
  CPU utilisation: a.T0 100%
  link utilisation:
  tau (last sample): -10.9867 22.2412 0.117883 -0.0196324 -0.00827061 -0.00209664

prediction, host_fed (steady window: samples [10, 18); formula t(F_i)+t(F_i->F_i+1) at i = 5)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1    234.25    172.40    119.32     56.68     49.87     29.32    107.19     62.46
    2    234.25    172.40    119.61     56.68     49.87     29.32    227.69     74.83
    3    234.25    172.40    119.52     56.68     49.87     29.32    346.88     87.20
    4    234.25    172.40    117.92     56.68     97.91     43.00    471.23     99.57
    5    234.25    172.40    180.91    153.29      2.55     29.32    591.25    111.94
    6    234.25    172.40         -     56.68         -         -    719.02    235.50
  period 855.25 against a lower bound of 312.20 for this placement and buffering
  period - formula = 440.08 on a.T8: CPU sharing 0.00 + channel instructions 13.30 + forwarding 68.45 + I/O 2.25 + scheduling 36.75 + waiting 319.33
  CPU utilisation: a.T0 51% a.T1 24% a.T2 49% a.T3 24% a.T4 45% a.T5 24% a.T6 41% a.T7 26% a.T8 42% b.T0 32% b.T1 31% b.T2 24%
  link utilisation: a.T0.0 out 4% a.T0.2 out 5% a.T0.3 out 12% a.T1.0 out 1% a.T1.1 out 1% a.T1.2 out 1% a.T2.0 out 4% a.T2.1 out 3% a.T2.2 out 5% a.T2.3 out 11% a.T3.0 out 3% a.T3.1 out 1% a.T3.2 out 1% a.T3.3 out 1% a.T4.0 out 4% a.T4.1 out 3% a.T4.2 out 5% a.T4.3 out 10% a.T5.0 out 3% a.T5.1 out 1% a.T5.2 out 1% a.T5.3 out 1% a.T6.0 out 3% a.T6.1 out 3% a.T6.2 out 5% a.T6.3 out 9% a.T7.0 out 3% a.T7.1 out 1% a.T7.2 out 1% a.T8.0 out 3% a.T8.1 out 7% a.T8.2 out 15% b.T0.1 out 7% b.T0.2 out 9% b.T0.3 out 1% b.T1.1 out 4% b.T1.2 out 5% b.T2.0 out 4% b.T2.1 out 1% host out 6%
  tau (last sample): -10.5412 22.9057 0.195619 -0.0195667 -0.00723804 -0.00203354

prediction, free_running (steady window: samples [10, 16); formula t(F_i)+t(F_i->F_i+1) at i = 5)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B    src->F   B->sink
    1    234.25    172.40    100.58     56.28     49.87     29.32      1.25      1.80
    2    234.25    172.40    100.87     56.28     49.87     29.32      1.25      1.80
    3    234.25    172.40    101.07     56.28     49.87     29.32      1.25      1.80
    4    234.25    172.40    100.58     56.28     98.36     43.00      1.25      1.80
    5    234.25    172.40    179.96    151.54     49.38     29.32      1.25      1.80
    6    234.25    172.40         -     56.68         -         -      1.25      1.80
  period 445.39 against a lower bound of 312.20 for this placement and buffering
  period - formula = 31.18 on a.T8: CPU sharing 0.00 + channel instructions 13.55 + forwarding 32.95 + I/O 1.17 + scheduling 20.00 + waiting -36.48
  CPU utilisation: a.T0 60% a.T1 44% a.T2 62% a.T3 45% a.T4 58% a.T5 45% a.T6 58% a.T7 48% a.T8 68% b.T0 51% b.T1 59% b.T2 42%
  link utilisation: a.T0.2 out 9% a.T0.3 out 12% a.T1.0 out 1% a.T1.1 out 2% a.T1.2 out 1% a.T2.0 out 2% a.T2.1 out 5% a.T2.2 out 9% a.T2.3 out 12% a.T3.0 out 6% a.T3.1 out 2% a.T3.2 out 1% a.T3.3 out 1% a.T4.0 out 2% a.T4.1 out 5% a.T4.2 out 9% a.T4.3 out 12% a.T5.0 out 6% a.T5.1 out 2% a.T5.2 out 1% a.T5.3 out 1% a.T6.0 out 2% a.T6.1 out 5% a.T6.2 out 9% a.T6.3 out 12% a.T7.0 out 6% a.T7.1 out 2% a.T7.2 out 2% a.T8.0 out 2% a.T8.1 out 11% a.T8.2 out 23% b.T0.1 out 10% b.T0.2 out 14% b.T0.3 out 1% b.T1.1 out 7% b.T1.2 out 9% b.T2.0 out 6% b.T2.1 out 2%
  tau (last sample): -10.5412 22.9057 0.195619 -0.0195667 -0.00723804 -0.00203354

modified, host_fed (steady window: samples [10, 18); formula t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1    234.25    172.40     94.61      4.10     51.19     45.42    107.06     51.44
    2    234.25    172.40     97.12      9.70     51.19     43.95    224.90     62.46
    3    234.25    172.40     93.53     13.85     51.17     43.95    341.18     73.48
    4    234.25    172.40     93.53      3.35     51.39     43.20    458.24     84.50
    5    234.25    172.40     93.53     10.45     51.17     44.15    582.02    137.92
    6    234.25    172.40         -      9.70         -         -    691.24    107.17
  period 825.81 against a lower bound of 406.65 for this placement and buffering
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
  period 490.96 against a lower bound of 406.65 for this placement and buffering
  period - formula = 84.31 on a.T0: CPU sharing 0.00 + channel instructions 18.89 + forwarding 13.49 + I/O 2.25 + scheduling 12.66 + waiting 37.03
  CPU utilisation: a.T0 97% a.T1 99% a.T2 98% a.T3 97% a.T4 97% a.T5 91%
  link utilisation: a.T0.2 out 13% a.T1.1 out 13% a.T1.2 out 13% a.T2.1 out 13% a.T2.2 out 13% a.T3.1 out 13% a.T3.2 out 13% a.T4.1 out 13% a.T4.2 out 13% a.T5.1 out 13%
  tau (last sample): -10.5876 22.7144 0.185944 -0.0198885 -0.00736553 -0.00206368
