$ tsim run configs/experiments/fast9_puma560.json
fast9_puma560: 6 joints, 20 samples, dt 0.001 s, float precision, hold predictor (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1423.05    1112.20  1.279    3389.32    2850.76     3/2    5612.76     1.00   1.00  fast9x1
prediction           12     803.54     337.04  2.384    1183.17    2554.87     4/1    4290.52     1.77   0.15  fast9x2
modified              6     763.01     280.35  2.722    1266.08    2460.49     5/2    4693.84     1.87   0.31  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    1328.70    1112.20  1.195    4214.90    2621.90     1/2    2621.90     1.00   1.00  fast9x1
prediction           12     358.93     341.83  1.050    1404.09    2145.13     6/1    3293.44     3.70   0.31  fast9x2
modified              6     360.64     280.35  1.286    1346.01    1887.41     9/3    4553.26     3.68   0.61  fast9x1

host I/O (host-fed period - free-running period): sequential 94.35 prediction 444.61 modified 402.37
C004 connections made for prediction: a.T0.3-a.T2.0 a.T2.3-a.T4.0 a.T4.3-a.T6.0 a.T6.3-a.T8.0 a.T1.0-a.T3.0 a.T3.3-a.T5.0 a.T5.3-a.T7.0 b.T0.3-b.T2.0

sequential, host_fed (steady window: samples [10, 16); formula sum over i of t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1     49.20     44.50      4.25      3.35      2.55      2.15    106.29     51.44
    2    100.00    114.40      4.25      3.35      2.55      2.15    207.17     51.44
    3    164.40    115.95      4.25      3.35      4.25      2.15    308.05    108.59
    4    149.45     65.20      4.25      3.35      4.25      2.15    408.93     51.44
    5    142.55     39.15      4.25      3.35      2.55      2.15    509.81     51.44
    6    104.50     22.90         -      3.35         -         -    609.74     51.44
  period 1423.05 against a lower bound of 1112.20 for this placement and buffering
  period - formula = 310.85 on a.T0: CPU sharing 0.00 + channel instructions 152.20 + forwarding 66.90 + I/O 12.25 + scheduling 79.50 + waiting 0.00
  CPU utilisation: a.T0 100%
  link utilisation: a.T0.0 out 3% host out 4%
  tau (last sample): -10.9867 22.2412 0.117883 -0.0196324 -0.00827061 -0.00209664

sequential, free_running (steady window: samples [10, 16); formula sum over i of t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B    src->F   B->sink
    1     49.20     44.50      4.25      3.35      2.55      2.15      1.25      4.80
    2    100.00    114.40      4.25      3.35      2.55      2.15      1.25     12.30
    3    164.40    115.95      4.25      3.35      2.55      2.15      1.25     12.30
    4    149.45     65.20      4.25      3.35      2.55      2.15      1.25     12.30
    5    142.55     39.15      4.25      3.35      2.55      2.15      1.25     11.55
    6    104.50     22.90         -      3.35         -         -      1.25     34.85
  period 1328.70 against a lower bound of 1112.20 for this placement and buffering
  period - formula = 216.50 on a.T0: CPU sharing 0.00 + channel instructions 152.75 + forwarding 0.00 + I/O 12.00 + scheduling 51.75 + waiting 0.00
  CPU utilisation: a.T0 100%
  link utilisation:
  tau (last sample): -10.9867 22.2412 0.117883 -0.0196324 -0.00827061 -0.00209664

prediction, host_fed (steady window: samples [10, 18); formula t(F_i)+t(F_i->F_i+1) at i = 5)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1     49.20     44.50    120.42     56.68     49.87     29.32    106.84     79.73
    2    100.00    114.40    119.94     56.68     49.87     29.32    226.59     74.83
    3    164.40    115.95    121.67     56.68     49.87     29.32    356.98     87.20
    4    149.45     65.20    119.62     56.68     99.61     43.00    467.29     99.57
    5    142.55     39.15    194.49    156.08      2.55     29.32    587.59    132.46
    6    104.50     22.90         -     56.68         -         -    719.08    183.89
  period 803.54 against a lower bound of 242.35 for this placement and buffering
  period - formula = 466.50 on a.T8: CPU sharing 0.00 + channel instructions 13.30 + forwarding 68.45 + I/O 2.25 + scheduling 36.75 + waiting 345.75
  CPU utilisation: a.T0 31% a.T1 9% a.T2 35% a.T3 18% a.T4 39% a.T5 18% a.T6 33% a.T7 14% a.T8 33% b.T0 17% b.T1 17% b.T2 7%
  link utilisation: a.T0.0 out 4% a.T0.2 out 6% a.T0.3 out 14% a.T1.0 out 1% a.T1.1 out 2% a.T1.2 out 1% a.T2.0 out 5% a.T2.1 out 3% a.T2.2 out 6% a.T2.3 out 13% a.T3.0 out 4% a.T3.1 out 2% a.T3.2 out 1% a.T3.3 out 1% a.T4.0 out 4% a.T4.1 out 3% a.T4.2 out 6% a.T4.3 out 12% a.T5.0 out 4% a.T5.1 out 2% a.T5.2 out 1% a.T5.3 out 1% a.T6.0 out 4% a.T6.1 out 3% a.T6.2 out 6% a.T6.3 out 11% a.T7.0 out 4% a.T7.1 out 2% a.T7.2 out 1% a.T8.0 out 3% a.T8.1 out 8% a.T8.2 out 16% b.T0.1 out 8% b.T0.2 out 10% b.T0.3 out 1% b.T1.1 out 5% b.T1.2 out 6% b.T2.0 out 5% b.T2.1 out 1% host out 7%
  tau (last sample): -10.5412 22.9057 0.195619 -0.0195667 -0.00723804 -0.00203354

prediction, free_running (steady window: samples [10, 15); formula t(F_i)+t(F_i->F_i+1) at i = 5)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B    src->F   B->sink
    1     49.20     44.50    100.58     56.28     49.87     29.32      1.25      1.80
    2    100.00    114.40    100.58     56.28     49.87     29.32      1.25      1.80
    3    164.40    115.95    100.58     56.28     49.87     29.32      1.25      1.80
    4    149.45     65.20    100.58     56.28    117.97     43.00      1.25      1.80
    5    142.55     39.15    199.28    169.71     49.38     29.32      1.25      1.80
    6    104.50     22.90         -     56.68         -         -      1.25      1.80
  period 358.93 against a lower bound of 242.35 for this placement and buffering
  period - formula = 17.10 on a.T8: CPU sharing 0.00 + channel instructions 13.55 + forwarding 32.95 + I/O 1.00 + scheduling 19.80 + waiting -50.20
  CPU utilisation: a.T0 16% a.T1 19% a.T2 34% a.T3 39% a.T4 52% a.T5 40% a.T6 48% a.T7 30% a.T8 58% b.T0 27% b.T1 37% b.T2 10%
  link utilisation: a.T0.2 out 12% a.T0.3 out 17% a.T1.0 out 1% a.T1.1 out 2% a.T1.2 out 1% a.T2.0 out 3% a.T2.1 out 6% a.T2.2 out 12% a.T2.3 out 17% a.T3.0 out 8% a.T3.1 out 2% a.T3.2 out 1% a.T3.3 out 1% a.T4.0 out 3% a.T4.1 out 6% a.T4.2 out 12% a.T4.3 out 17% a.T5.0 out 8% a.T5.1 out 2% a.T5.2 out 1% a.T5.3 out 1% a.T6.0 out 3% a.T6.1 out 6% a.T6.2 out 12% a.T6.3 out 17% a.T7.0 out 8% a.T7.1 out 2% a.T7.2 out 3% a.T8.0 out 3% a.T8.1 out 15% a.T8.2 out 31% b.T0.1 out 14% b.T0.2 out 18% b.T0.3 out 1% b.T1.1 out 9% b.T1.2 out 12% b.T2.0 out 8% b.T2.1 out 2%
  tau (last sample): -10.5412 22.9057 0.195619 -0.0195667 -0.00723804 -0.00203354

modified, host_fed (steady window: samples [11, 17); formula t(F_i)+t(B_i) at i = 3)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1     49.20     44.50     95.08      4.10     51.19     48.09    108.14     51.44
    2    100.00    114.40     93.53      5.85     51.19     44.95    224.59     62.46
    3    164.40    115.95     93.53      9.70     51.17     44.95    368.29     80.67
    4    149.45     65.20     93.53     11.40     52.94     43.95    477.40    112.41
    5    142.55     39.15     93.53      9.70     55.96     44.15    586.89    139.12
    6    104.50     22.90         -      9.70         -         -    698.59    202.81
  period 763.01 against a lower bound of 280.35 for this placement and buffering
  period - formula = 482.67 on a.T2: CPU sharing 0.00 + channel instructions 27.25 + forwarding 122.75 + I/O 2.25 + scheduling 57.75 + waiting 272.67
  CPU utilisation: a.T0 42% a.T1 61% a.T2 64% a.T3 51% a.T4 42% a.T5 26%
  link utilisation: a.T0.0 out 5% a.T0.2 out 16% a.T1.1 out 13% a.T1.2 out 15% a.T2.1 out 13% a.T2.2 out 14% a.T3.1 out 12% a.T3.2 out 13% a.T4.1 out 11% a.T4.2 out 12% a.T5.1 out 10% host out 7%
  tau (last sample): -10.5876 22.7144 0.185944 -0.0198885 -0.00736553 -0.00206368

modified, free_running (steady window: samples [10, 18); formula t(F_i)+t(B_i) at i = 3)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B    src->F   B->sink
    1     49.20     44.50     77.00      3.35     50.29     45.01      1.25      1.80
    2    100.00    114.40     89.73      3.35     51.17     43.20      1.25      1.80
    3    164.40    115.95     96.65      3.35     37.34     42.65      1.25      2.55
    4    149.45     65.20     77.20      9.70     51.32     48.60      1.25      1.80
    5    142.55     39.15     77.20      9.70     55.24     51.33      1.25      2.55
    6    104.50     22.90         -      9.70         -         -      1.25      1.80
  period 360.64 against a lower bound of 280.35 for this placement and buffering
  period - formula = 80.29 on a.T2: CPU sharing 0.00 + channel instructions 28.65 + forwarding 27.05 + I/O 2.00 + scheduling 22.59 + waiting 0.00
  CPU utilisation: a.T0 38% a.T1 82% a.T2 100% a.T3 82% a.T4 72% a.T5 49%
  link utilisation: a.T0.2 out 19% a.T1.1 out 18% a.T1.2 out 19% a.T2.1 out 18% a.T2.2 out 19% a.T3.1 out 18% a.T3.2 out 19% a.T4.1 out 18% a.T4.2 out 19% a.T5.1 out 18%
  tau (last sample): -10.5876 22.7144 0.185944 -0.0198885 -0.00736553 -0.00206368
