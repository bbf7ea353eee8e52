kind: scenario
name: two_documents
terrain:
  soil: concrete-dry
duration: 2 s
---
duration: 3 s
