robot: bruce
fps: 30
clips:
  - {source: walk.bvh, map: m.yaml, label: Walk, start: 1.0e308}
