kind: soil
name: platform-mu-1.2
base: concrete-dry
description: "A tilt table's platform of high friction, so that the tractor tips before it slides (tests only)"
friction_coefficient: 1.2
