# The 2D grid domain: 10 occupancy maps of 64 x 48 cells with 10 connected queries each
# (benchmark_configs/scenarios/grid2d/mapNNNN.grid, format "grid2d 1" in docs/scenarios.md).
# Not an mgs_benchmark configuration (that program plans for URDF robots): grid programs and tests read the maps
# with ompl_mgs::readGridMap and plan on the cell lattice with the settings below.
grid2d:
  maps: scenarios/grid2d
  connectivity: 8        # 8-connected moves, diagonal cost sqrt(2), as in the paper's Fig. 1
  suboptimality: 10      # the bound of Fig. 1
  planners: [MGS, WAStar]
  time_limit: 5
