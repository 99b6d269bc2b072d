$ tsim run configs/experiments/fast9_puma560.json --samples 10 > /dev/null
tsim run: warning: sequential (host_fed): period 1924.85 us is below its lower bound 2175.30 us, which every steady state respects: 10 samples do not reach a steady state (steady window: samples [5, 8)); run more samples (--samples)
tsim run: warning: sequential (free_running): period 1734.25 us is below its lower bound 2175.30 us, which every steady state respects: 10 samples do not reach a steady state (steady window: samples [5, 8)); run more samples (--samples)
