# Learning of door kinematic models and the semantic map (src/learning, src/semantic_map).
# Every field is optional; the values below are the defaults.

# The semantic map's directory is the mission configuration's `data_dir` (default.yaml).

# MLESAC + EM fitting (thesis 6.4) and the observation model.
fit:
  sigma: 0.005            # Gaussian noise of a handle observation, m (eq. 6.4)
  sigma_rotation: 0.035   # orientation noise, rad per axis (~2 deg), when poses are given
  e_max: 0.5              # outliers uniform within ±e_max of the model, m (eq. 6.5)
  max_hypotheses: 24      # MLESAC hypotheses per model, at most (99 % for 40 % outliers, s = 3)
  min_hypotheses: 8       # ... and at least
  confidence: 0.99        # stop sampling once an outlier-free sample is this likely
  em_iterations: 20       # EM iterations for the mixing coefficient gamma, at most
  em_tolerance: 0.0001    # EM stops once gamma changes by less than this
  refine_rounds: 3        # rounds of weighted least squares + EM after MLESAC
  lm_iterations: 15       # Levenberg-Marquardt iterations per round (revolute)
  max_radius: 1.2         # largest revolute radius, m (household hinge-to-handle radii are < ~1.2 m;
                          # a larger arc is read as a straight line)
  parameter_count: intrinsic  # BIC k: intrinsic (3, 4, 6) or thesis (3, 6, 7)
  seed: 7                 # hypothesis sampler seed (fits are deterministic)

# Learning from demonstrations (thesis 6.8).
demonstration:
  voxel_size: 0.02        # voxel grid edge, m
  cluster_distance: 0.05  # Euclidean clustering distance d_th, m
