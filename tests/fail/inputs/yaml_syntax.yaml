mesofrac:
  Job: field
  Field: [unclosed
