$ tsim validate configs/boards/fast9x3.json
configs/boards/fast9x3.json: ok
platform fast9x3: 3 board(s), 27 processors, 24 wires, 2 cables, 0 C004 connections (auto: made for each mapping), host via C012
  pipeline order: a.T0 a.T1 a.T2 a.T3 a.T4 a.T5 a.T6 a.T7 a.T8 b.T0 b.T1 b.T2 b.T3 b.T4 b.T5 b.T6 b.T7 b.T8 c.T0 c.T1 c.T2 c.T3 c.T4 c.T5 c.T6 c.T7 c.T8
  link speeds checked against configs/hardware/link.json
