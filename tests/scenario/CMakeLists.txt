dualcap_add_test(test_outcome SOURCES test_outcome.cpp LIBS dualcap::scenario)
dualcap_add_test(test_direct_cases SOURCES test_direct_cases.cpp LIBS dualcap::scenario)
dualcap_add_test(test_coupling_accuracy SOURCES test_coupling_accuracy.cpp LIBS dualcap::scenario)
dualcap_add_test(test_capture_physics SOURCES test_capture_physics.cpp LIBS dualcap::scenario)
