slip_add_test(slip_sim_tests sim
  SOURCES mesh_loader_test.cpp urdf_loader_test.cpp world_test.cpp
  LIBS slip_sim)
