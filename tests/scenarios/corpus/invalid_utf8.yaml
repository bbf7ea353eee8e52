kind: scenario
name: invalid_utf8
description: "Straﬂe"
terrain:
  soil: concrete-dry
duration: 2 s
