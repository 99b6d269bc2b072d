$ tsim explore configs/experiments/fast9_puma560.json --variant modified --objective latency --budget 3 --format json | python3 -m json.tool --indent 1 | head -n 23
{
 "experiment": "fast9_puma560",
 "variant": "modified",
 "platform": "fast9x1",
 "feeding": "free_running",
 "objective": "latency",
 "method": "heuristic",
 "why": "heuristic search: the design space of 312 candidates (P = 1..6 processors from every start, single or double buffering, F or B tasks of a shared processor at high priority, F or B tasks of a shared processor spawned first, 1 board) exceeds the budget of 3 runs, so a seeded local search (seed 1) simulated 3 of them: the variant's own layout, then the neighbours of the Pareto front, then seeded picks",
 "space": 312,
 "budget": 3,
 "seed": 1,
 "best": {
  "processors": 6,
  "buffering": "single",
  "period_s": 0.00051744,
  "latency_s": 0.00108079,
  "formula_s": 0.00036255,
  "ratio": 1.427223831195697,
  "bound_s": 0.0004198,
  "c004_connections": [
   "a.T2.0-a.T4.0",
   "a.T0.3-a.T2.3",
   "a.T1.0-a.T3.0",
