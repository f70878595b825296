nrtrack_add_test(models_test
  SOURCES blimp_model_test.cpp quadrotor_model_test.cpp jacobian_test.cpp
  LIBRARIES nrtrack_blimp_model nrtrack_quadrotor_model Eigen3::Eigen)
