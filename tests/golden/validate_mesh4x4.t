$ tsim validate configs/boards/mesh4x4.json
