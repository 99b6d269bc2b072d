$ tsim validate configs/boards/mesh4x4.json
configs/boards/mesh4x4.json: ok
platform mesh4x4: 1 board(s), 16 processors, 24 wires, 0 cables, 0 C004 connections, host via C012
  pipeline order: g.T0 g.T1 g.T2 g.T3 g.T7 g.T6 g.T5 g.T4 g.T8 g.T9 g.T10 g.T11 g.T15 g.T14 g.T13 g.T12
  link speeds checked against configs/hardware/link.json
