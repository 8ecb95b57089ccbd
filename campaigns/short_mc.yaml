# Monte Carlo of the paper's ten sequences in their short versions (scenarios/short/): 10 seeds each,
# 100 runs. radvio campaign campaigns/short_mc.yaml (docs/campaigns.md).
name: short_mc
scenarios:
  - ../scenarios/short/forest1_short.yaml
  - ../scenarios/short/forest2_short.yaml
  - ../scenarios/short/forest3_short.yaml
  - ../scenarios/short/forest4_short.yaml
  - ../scenarios/short/indoor_dark1_short.yaml
  - ../scenarios/short/indoor_dark2_short.yaml
  - ../scenarios/short/indoor_fog1_short.yaml
  - ../scenarios/short/indoor_fog2_short.yaml
  - ../scenarios/short/field1_short.yaml
  - ../scenarios/short/field2_short.yaml
configurations: [rio, vio, radvio, rrxio]
seeds: 10
seed_base: 1
priors: {radar_mount_sigma_deg: 1.35}
out: runs/campaigns/short_mc
