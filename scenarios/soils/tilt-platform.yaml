kind: soil
name: tilt-platform
base: concrete-dry
description: "A tilt table's platform with a high-friction surface, so that a tractor tips before it slides; stands in for the stops that hold the downhill wheels on an ISO 16231-2 / OECD tilting platform"
source: "estimate: friction high enough that the default tractor with the widest rear track of the overturn map (2.1 m, about 41 deg) tips before it slides"
friction_coefficient: 1.0
