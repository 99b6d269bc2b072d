$ tsim validate configs/experiments/fast9_puma560.json
configs/experiments/fast9_puma560.json: ok
experiment fast9_puma560: robot configs/robots/puma560.json, trajectory configs/robots/trajectories/puma560_sinusoid.json, 20 samples, dt 0.001 s, float precision, predictor hold
  sequential: mapping: generated sequential on fast9x1; 33 messages per sample, 0 of them forwarded, longest route 1 links
    C004 connections made: none
  prediction: mapping: generated prediction on fast9x2; 33 messages per sample, 13 of them forwarded, longest route 7 links
    C004 connections made: a.T0.3-a.T2.0 a.T2.3-a.T4.0 a.T4.3-a.T6.0 a.T6.3-a.T8.0 a.T1.0-a.T3.0 a.T3.3-a.T5.0 a.T5.3-a.T7.0 b.T0.3-b.T2.0
  modified: mapping: generated modified on fast9x1; 33 messages per sample, 10 of them forwarded, longest route 6 links
    C004 connections made: none
  default hardware files: cpu configs/hardware/t805.json, link configs/hardware/link.json, c004 configs/hardware/c004.json, host configs/hardware/host.json, code_model configs/hardware/code_model.json
