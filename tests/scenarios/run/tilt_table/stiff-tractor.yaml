kind: tractor
name: stiff-tractor
base: default-2wd
description: "The default tractor on tyres ten times stiffer vertically, Jurkat-Brady on both axles (the road model: Coulomb friction on a hard surface; tests only)"
front:
  tyre: stiff-front.yaml
  tyre_model: jurkat-brady
rear:
  tyre: stiff-rear.yaml
  tyre_model: jurkat-brady
