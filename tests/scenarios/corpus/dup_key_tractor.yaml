kind: tractor
name: dup-key-tractor
mass: 3000 kg
mass: 3500 kg
