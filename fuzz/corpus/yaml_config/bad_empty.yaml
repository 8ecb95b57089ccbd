# expect: is empty: expected a YAML map of settings
