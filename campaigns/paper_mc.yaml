# Monte Carlo of the paper's ten sequences at full length: 10 seeds each,
# 100 runs. radvio campaign campaigns/paper_mc.yaml (docs/campaigns.md).
name: paper_mc
scenarios:
  - ../scenarios/forest1.yaml
  - ../scenarios/forest2.yaml
  - ../scenarios/forest3.yaml
  - ../scenarios/forest4.yaml
  - ../scenarios/indoor_dark1.yaml
  - ../scenarios/indoor_dark2.yaml
  - ../scenarios/indoor_fog1.yaml
  - ../scenarios/indoor_fog2.yaml
  - ../scenarios/field1.yaml
  - ../scenarios/field2.yaml
configurations: [rio, vio, radvio, rrxio]
seeds: 10
seed_base: 1
priors: {radar_mount_sigma_deg: 1.35}
out: runs/campaigns/paper_mc
