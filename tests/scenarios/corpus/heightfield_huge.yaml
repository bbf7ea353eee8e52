kind: scenario
name: heightfield_huge
terrain:
  shape: heightfield
  file: huge.png
  soil: concrete-dry
duration: 2 s
