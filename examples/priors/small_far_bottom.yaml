# A structured prior for the generated small building (60 x 60 cells, row 0 at the top):
#   comres run --task search --prior-regions examples/priors/small_far_bottom.yaml
# Entries combine by maximum; each may carry a weight in [0, 1] (default 1).
regions:
  - name: far bottom rooms          # a heat map drawn like the map image, read next to this file
    heatmap: small_far_bottom.png
  - name: far end of the corridor   # rows 27..32, cols 50..59
    box: [27, 50, 33, 60]
    weight: 0.5
