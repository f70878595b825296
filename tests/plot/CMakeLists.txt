nrtrack_add_test(plot_test
  SOURCES run_plot_test.cpp
  LIBRARIES nrtrack::plot)
