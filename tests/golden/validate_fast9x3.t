$ tsim validate configs/boards/fast9x3.json
