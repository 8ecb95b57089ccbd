# expect: must be a YAML map of settings at the top level
- name
- scene
