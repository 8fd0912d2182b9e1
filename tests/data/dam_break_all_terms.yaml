# A coarse dam break (Case1's geometry at dx = 0.06 m: some 1 700
# particles) with every term of issue 15 that a box allows at once:
# delta-SPH density diffusion (its gradient sweep), mDBC no-slip (the ghost
# velocities), particle shifting (Lind). Tests threads_all_terms (1 and 2
# threads give the same files bit for bit) and resume_physics_changed (its
# mDBC part). Not a physical case: the terms' choice is for coverage.
# Keys: README.md, "YAML case files".
options:
  start: new                        # new, restart, new_with_checkpoints, restart_with_checkpoints
  kernel: wendland                  # gaussian, quadratic, cubic_spline, wendland
  integrator: predictor_corrector   # predictor_corrector, verlet, symplectic, beeman
  density_filter: mls               # none, shepard, mls
  filter_period: 30                 # steps between filter passes
  kernel_correction: none           # none, kernel, gradient
  viscosity: artificial             # artificial, laminar, laminar_sps
  viscosity_value: 0.85             # alpha
  vorticity: false                  # write the vorticity
  eos: tait                         # equation of state: tait, ideal_gas, morris
  h_swl: 2.0                        # depth for the speed of sound (m)
  sound_coef: 20.0                  # speed-of-sound coefficient (10 - 40)
  boundary: dynamic                 # repulsive, dynamic
  dbc_period: 15                    # steps between density corrections (1 = none)
  h_coefficient: 0.92               # h = coefficient * sqrt(dx^2 + dz^2)
  riemann: none                     # Riemann solver: none, conservative, non_conservative
  precision: single                 # of the solver's positions: single, double
physics:                            # beyond the legacy: written to PHYSICS beside INDAT
  density_diffusion: antuono       # density diffusion: none, molteni, fourtakas, antuono
  density_diffusion_delta: 0.1      # delta of the density diffusion
  mdbc: no_slip                     # modified dynamic boundaries: none, no_slip, free_slip
  shifting: lind                    # particle shifting: none, lind
domain:
  geometry: box                     # box, beach, external
  lattice: body_centred_cubic       # fluid lattice: simple_cubic, body_centred_cubic
  length: 4.0                       # LX (m)
  height: 4.0                       # LZ (m)
  dx: 0.06                          # particle spacing (m)
  dz: 0.06
  slope: 0.0                        # floor inclination (degrees)
  periodic: {x: false, y: false, z: false}
  boundary_layers: 5                # as thick as the kernel's support (mDBC)
walls: []                           # internal walls: - {x: X, ztop: Z}
obstacles: []
wavemakers: []
gates: []
bodies: []                          # floating bodies
fluid:
  initial: fill                     # set, fill, drop
  correct_pressure: false           # hydrostatic pressure on the boundaries
  regions:                          # filled rectangles (m)
    - {xmin: 0.06, xmax: 1.0, zmin: 0.06, zmax: 2.0}
time:
  end: 3.0                          # tmax (s)
  output_interval: 0.02             # out (s)
  output_start: 0.0                 # trec_ini (s)
  detailed_output: {interval: 0.0005, start: 1.0, end: -1.0} # end < start: none
  dt: 0.0002                        # initial time step (s)
  variable_dt: true
  cfl: 0.2                          # Courant number
legacy:
  compiler: 1                       # the legacy makefile's compiler (ignored)
