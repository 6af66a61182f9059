# expect: bad_engine\.yaml:4:9: key 'engine': unknown engine 'kubernetes' \(allowed: local, slurm\)
name: bad_engine
scenario: scenarios/ci/lidar_town01_short.yaml
engine: kubernetes
