# Profile "quick": a fraction of the paper's budget for people iterating (about 15 minutes per
# policy on 2 cores). Terrain is generated at full size in every profile.
terrain: {}
