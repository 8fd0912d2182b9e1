# Case1, the 2D dam break (cases/Case1/Case1.yaml), with the physics
# beyond SPHysics that matches Martin & Moyce (1952) best at Case1's
# resolution (issue 15; tests/validation/RESULTS.md, "Martin & Moyce", has
# the runs this choice comes from):
#  - mDBC, free-slip (physics.mdbc): the wall takes the fluid's density
#    extrapolated to it, so the fluid meets the wall without DBC's cushion
#    of about a spacing; free-slip because the real boundary layer (Re about
#    4e4 in the experiment) is far thinner than a particle, and a no-slip
#    wall at this resolution holds the column up (29 % too high at
#    tau = 2.21). The walls and bed are five layers thick
#    (domain.boundary_layers), as the kernel's support needs;
#  - Fourtakas density diffusion (delta 0.1): a smooth pressure field with
#    the hydrostatic one left alone;
#  - sound_coef 20: c0 = 20 sqrt(g h_SWL) = 89 m/s, ten times the surge's
#    largest speed 2 sqrt(g 2a) (Mach 0.1; at 10, Mach 0.2, the column
#    spreads too soon and the early front runs ahead further);
#  - alpha 0.85: what the early front (T = 0.84 to 1.43, where the
#    experiment lags any of our runs) needs; less lets it run 8 to 16 %
#    ahead, more slows the late front. The viscosity scales with
#    alpha c0 (alpha 0.5 at 40 gave what alpha 1.0 at 20 gives).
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
  density_diffusion: fourtakas      # density diffusion: none, molteni, fourtakas, antuono
  density_diffusion_delta: 0.1      # delta of the density diffusion
  mdbc: free_slip                   # modified dynamic boundaries: none, no_slip, free_slip
  shifting: none                    # particle shifting: none, lind
domain:
  geometry: box                     # box, beach, external
  lattice: body_centred_cubic       # fluid lattice: simple_cubic, body_centred_cubic
  length: 4.0                       # LX (m)
  height: 4.0                       # LZ (m)
  dx: 0.03                          # particle spacing (m)
  dz: 0.03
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
    - {xmin: 0.03, xmax: 1.0, zmin: 0.03, zmax: 2.0}
time:
  end: 3.0                          # tmax (s)
  output_interval: 0.02             # out (s)
  output_start: 0.0                 # trec_ini (s)
  detailed_output: {interval: 0.0005, start: 1.0, end: -1.0} # end < start: none
  dt: 0.0001                        # initial time step (s)
  variable_dt: true
  cfl: 0.2                          # Courant number
legacy:
  compiler: 1                       # the legacy makefile's compiler (ignored)
