kind: trailer
name: farm-trailer-5t
description: "single-axle tipping farm trailer, 2 t empty with 3 t of grain: 5 t on the drawbar of the default tractor"
source: "estimates throughout (no data sheet): masses and sizes typical of 5-6 t gross single-axle farm trailers; the 13.6-38 tyre file stands in for a flotation trailer tyre"

empty:
  mass: 2000 kg                  # estimate: frame, steel body, drawbar, axle, wheels and tyres
  cg_ahead_of_axle: 0.5 m        # estimate: the axle a little behind the middle of the body
  cg_height: 0.8 m               # estimate: frame at about 0.9 m on 0.8 m radius wheels
  # Estimates about the empty trailer's centre of mass: radii of gyration 0.8 m (roll), 1.5 m
  # (pitch) and 1.6 m (yaw) for a 4.5 m long, 2 m wide frame and body.
  roll_inertia: 1300 kg*m^2
  pitch_inertia: 4500 kg*m^2
  yaw_inertia: 5000 kg*m^2

payload:
  mass: 3000 kg                  # about 4 m^3 of wheat at 750 kg/m^3
  cg_ahead_of_axle: 0.4 m        # estimate: loaded evenly, body centred a little ahead of the axle
  cg_height: 1.4 m               # estimate: body floor at about 1.1 m, grain 0.6 m deep
  length: 3.6 m                  # the grain as a uniform box filling the body
  width: 1.9 m
  height: 0.6 m

drawbar:
  length: 4.0 m                  # estimate: hitch eye to axle, horizontal
  eye_height: 0.45 m             # level with the default tractor's drawbar

axle:
  tyre: 13.6-38-estimate         # stand-in for a flotation trailer tyre of similar size (estimate)
  tyre_model: ""                 # "": the project's default model, spoke
  tyre_map: auto
  track: 1.80 m                  # estimate
  wheel_inertia: 25 kg*m^2       # estimate: about 120 kg of wheel and tyre, radius of gyration 0.45 m
  tyre_vertical_damping_ratio: 0.15

brakes:
  torque_max: 8000 N*m           # estimate, each wheel: 0.4 g of the loaded trailer at full input (0.775 m radius)
  lock_speed: 1e-5 rad/s         # regularisation, as the tractor's
