# expect: is not valid YAML
name: [unclosed
scene: {type: flat
