$ tsim validate configs/experiments/fast9_puma560.json
