$ tsim run configs/experiments/fast9_puma560.json
fast9_puma560: 6 joints, 20 samples, dt 0.001 s, float precision, hold predictor, general implementation (times in microseconds)

host fed (the paper's scheme: the host sends q, q', q'' and collects tau every sample)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2481.28    2175.30  1.141    5912.52    4522.43     2/2    5334.43     1.00   1.00  fast9x1
prediction           12     834.18     390.81  2.134    1421.21    3571.36     6/1    6995.67     2.97   0.25  fast9x2
modified              6     800.13     362.55  2.207    1499.74    3438.85       -          -     3.10   0.52  fast9x1

free running (trajectory in each F_i's memory, tau taken on B_i's transputer; no host link traffic)
variant           procs     period    formula  ratio    latency    1st tau  settle settled at  speedup effic.  platform
sequential            1    2387.30    2175.30  1.097    7090.98    4613.85     3/2    9388.45     1.00   1.00  fast9x1
prediction           12     420.21     389.86  1.078    1462.66    3202.51       -          -     5.68   0.47  fast9x2
modified              6     448.40     362.55  1.237    1449.56    2928.43       -          -     5.32   0.89  fast9x1

host I/O (host-fed period - free-running period): sequential 93.97 prediction 413.97 modified 351.73
C004 connections made for prediction: a.T0.3-a.T2.0 a.T2.3-a.T4.0 a.T4.3-a.T6.0 a.T6.3-a.T8.0 a.T1.0-a.T3.0 a.T3.3-a.T5.0 a.T5.3-a.T7.0 b.T0.3-b.T2.0

sequential, host_fed (steady window: samples [10, 16); formula sum over i of t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1    209.90    152.65      4.25      3.35      2.55      2.15    106.29     51.44
    2    209.90    152.65      4.25      3.35      2.55      2.15    207.17     51.44
    3    209.90    152.65      4.25      3.35      2.55      2.15    308.05     51.44
    4    209.90    152.65      4.25      3.35      2.55      2.15    408.93    113.34
    5    209.90    152.65      4.25      3.35      2.55      2.15    509.81     51.44
    6    209.90    152.65         -      3.35         -         -    609.74     51.44
  period 2481.28 against a lower bound of 2175.30 for this placement and buffering
  period - formula = 305.98 on a.T0: CPU sharing 0.00 + channel instructions 152.45 + forwarding 66.90 + I/O 12.00 + scheduling 74.62 + waiting 0.00
  CPU utilisation: a.T0 100%
  link utilisation: a.T0.0 out 1% host out 2%
  tau (last sample): -10.9867 22.2412 0.117883 -0.0196324 -0.00827061 -0.00209664

sequential, free_running (steady window: samples [10, 16); formula sum over i of t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B    src->F   B->sink
    1    209.90    152.65      4.25      3.35      2.55      2.15      1.25      8.10
    2    209.90    152.65      4.25      3.35      2.55      2.15      1.25      4.05
    3    209.90    152.65      4.25      3.35      2.55      2.15      1.25    170.20
    4    209.90    152.65      4.25      3.35      2.55      2.15      1.25    169.45
    5    209.90    152.65      4.25      3.35      2.55      2.15      1.25    166.90
    6    209.90    152.65         -      3.35         -         -      1.25    167.95
  period 2387.30 against a lower bound of 2175.30 for this placement and buffering
  period - formula = 212.00 on a.T0: CPU sharing 0.00 + channel instructions 152.75 + forwarding 0.00 + I/O 12.00 + scheduling 47.25 + waiting 0.00
  CPU utilisation: a.T0 100%
  link utilisation:
  tau (last sample): -10.9867 22.2412 0.117883 -0.0196324 -0.00827061 -0.00209664

prediction, host_fed (steady window: samples [10, 18); formula t(F_i)+t(F_i->F_i+1) at i = 5)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1    209.90    152.65    121.02     56.68     49.87     29.32    106.84     74.27
    2    209.90    152.65    123.09     56.68     49.87     29.32    227.69     74.83
    3    209.90    152.65    119.57     56.68     49.87     29.32    347.01     87.20
    4    209.90    152.65    117.92     56.68     97.91     43.00    466.86     99.57
    5    209.90    152.65    180.91    153.29      2.55     29.32    595.13    111.94
    6    209.90    152.65         -     56.68         -         -    718.25    235.76
  period 834.18 against a lower bound of 287.85 for this placement and buffering
  period - formula = 443.37 on a.T8: CPU sharing 0.00 + channel instructions 13.30 + forwarding 68.45 + I/O 2.25 + scheduling 36.75 + waiting 322.62
  CPU utilisation: a.T0 49% a.T1 22% a.T2 47% a.T3 22% a.T4 43% a.T5 22% a.T6 39% a.T7 24% a.T8 40% b.T0 30% b.T1 29% b.T2 22%
  link utilisation: a.T0.0 out 4% a.T0.2 out 6% a.T0.3 out 13% a.T1.0 out 1% a.T1.1 out 1% a.T1.2 out 1% a.T2.0 out 5% a.T2.1 out 3% a.T2.2 out 6% a.T2.3 out 12% a.T3.0 out 4% a.T3.1 out 1% a.T3.2 out 1% a.T3.3 out 1% a.T4.0 out 4% a.T4.1 out 3% a.T4.2 out 6% a.T4.3 out 11% a.T5.0 out 4% a.T5.1 out 1% a.T5.2 out 1% a.T5.3 out 1% a.T6.0 out 3% a.T6.1 out 3% a.T6.2 out 6% a.T6.3 out 10% a.T7.0 out 4% a.T7.1 out 1% a.T7.2 out 1% a.T8.0 out 3% a.T8.1 out 7% a.T8.2 out 15% b.T0.1 out 7% b.T0.2 out 9% b.T0.3 out 1% b.T1.1 out 4% b.T1.2 out 5% b.T2.0 out 4% b.T2.1 out 1% host out 6%
  tau (last sample): -10.5412 22.9057 0.195619 -0.0195667 -0.00723804 -0.00203354

prediction, free_running (steady window: samples [10, 18); formula t(F_i)+t(F_i->F_i+1) at i = 5)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B    src->F   B->sink
    1    209.90    152.65    100.58     56.28     49.87     29.32      1.25      1.80
    2    209.90    152.65    100.87     56.28     49.87     29.32      1.25      1.80
    3    209.90    152.65    101.07     56.28     49.87     29.32      1.25      1.80
    4    209.90    152.65    100.58     56.28     98.36     43.00      1.25      1.80
    5    209.90    152.65    179.96    150.59     49.38     29.32      1.25      1.80
    6    209.90    152.65         -     56.68         -         -      1.25      1.80
  period 420.21 against a lower bound of 287.85 for this placement and buffering
  period - formula = 30.35 on a.T8: CPU sharing 0.00 + channel instructions 13.55 + forwarding 32.95 + I/O 1.00 + scheduling 19.50 + waiting -36.65
  CPU utilisation: a.T0 52% a.T1 42% a.T2 58% a.T3 43% a.T4 55% a.T5 43% a.T6 55% a.T7 46% a.T8 66% b.T0 50% b.T1 56% b.T2 40%
  link utilisation: a.T0.2 out 10% a.T0.3 out 13% a.T1.0 out 1% a.T1.1 out 2% a.T1.2 out 1% a.T2.0 out 2% a.T2.1 out 5% a.T2.2 out 10% a.T2.3 out 13% a.T3.0 out 6% a.T3.1 out 2% a.T3.2 out 1% a.T3.3 out 1% a.T4.0 out 2% a.T4.1 out 5% a.T4.2 out 10% a.T4.3 out 13% a.T5.0 out 6% a.T5.1 out 2% a.T5.2 out 1% a.T5.3 out 1% a.T6.0 out 2% a.T6.1 out 5% a.T6.2 out 10% a.T6.3 out 13% a.T7.0 out 6% a.T7.1 out 2% a.T7.2 out 2% a.T8.0 out 2% a.T8.1 out 12% a.T8.2 out 25% b.T0.1 out 11% b.T0.2 out 14% b.T0.3 out 1% b.T1.1 out 7% b.T1.2 out 10% b.T2.0 out 6% b.T2.1 out 2%
  tau (last sample): -10.5412 22.9057 0.195619 -0.0195667 -0.00723804 -0.00203354

modified, host_fed (steady window: samples [10, 18); formula t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B   host->F   B->host
    1    209.90    152.65     94.11      6.55     51.39     52.20    106.88     51.44
    2    209.90    152.65     98.59     12.15     51.39     44.15    224.44     62.46
    3    209.90    152.65     93.50      3.35     51.39     44.15    341.96     73.48
    4    209.90    152.65     93.53      3.35     51.19     44.15    462.80     94.53
    5    209.90    152.65     93.53      3.35     51.17     45.15    581.95     95.52
    6    209.90    152.65         -      3.35         -         -    692.13    118.34
  period 800.13 against a lower bound of 362.55 for this placement and buffering
  period - formula = 437.58 on a.T0: CPU sharing 0.00 + channel instructions 15.70 + forwarding 147.55 + I/O 2.25 + scheduling 62.81 + waiting 209.26
  CPU utilisation: a.T0 74% a.T1 76% a.T2 72% a.T3 67% a.T4 63% a.T5 54%
  link utilisation: a.T0.0 out 4% a.T0.2 out 15% a.T1.1 out 12% a.T1.2 out 14% a.T2.1 out 11% a.T2.2 out 12% a.T3.1 out 11% a.T3.2 out 11% a.T4.1 out 10% a.T4.2 out 10% a.T5.1 out 9% host out 6%
  tau (last sample): -10.5876 22.7144 0.185944 -0.0198885 -0.00736553 -0.00206368

modified, free_running (steady window: samples [10, 18); formula t(F_i)+t(B_i) at i = 1)
    i    t(F_i)    t(B_i)    F->F+1      F->B    B+1->B    F+1->B    src->F   B->sink
    1    209.90    152.65     83.45      3.35     51.37     43.20      1.25      1.80
    2    209.90    152.65     77.40      3.35     51.34     43.60      1.25      3.30
    3    209.90    152.65     77.40      3.35     51.37     42.65      1.25      3.30
    4    209.90    152.65     77.40      3.35     51.17     43.60      1.25      1.80
    5    209.90    152.65     90.93      3.35      2.55     42.65      1.25      2.55
    6    209.90    152.65         -      3.35         -         -      1.25      2.55
  period 448.40 against a lower bound of 362.55 for this placement and buffering
  period - formula = 85.85 on a.T0: CPU sharing 0.00 + channel instructions 18.36 + forwarding 13.78 + I/O 2.25 + scheduling 11.81 + waiting 39.65
  CPU utilisation: a.T0 91% a.T1 98% a.T2 95% a.T3 93% a.T4 94% a.T5 88%
  link utilisation: a.T0.2 out 15% a.T1.1 out 14% a.T1.2 out 15% a.T2.1 out 14% a.T2.2 out 15% a.T3.1 out 14% a.T3.2 out 15% a.T4.1 out 14% a.T4.2 out 15% a.T5.1 out 14%
  tau (last sample): -10.5876 22.7144 0.185944 -0.0198885 -0.00736553 -0.00206368
