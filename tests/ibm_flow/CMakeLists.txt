# Immersed boundary in the flow: forcing, force and torque.
gibm_add_test(NAME ibm_forces SOURCES test_ibm_forces.cpp LIBS gibm_fluid RANKS 1 2 3 TIMEOUT 300)
# The long accuracy runs (steady Stokes flow, settling) run on 2 ranks: rank
# independence is ibm_forces' business.
gibm_add_test(NAME ibm_stokes SOURCES test_ibm_stokes.cpp LIBS gibm_fluid RANKS 2 TIMEOUT 600)
gibm_add_test(NAME ibm_free_fall SOURCES test_free_fall.cpp LIBS gibm_fluid RANKS 2 TIMEOUT 600)
gibm_add_test(NAME ibm_particle_scene SOURCES test_particle_scene.cpp LIBS gibm_fluid RANKS 1 2 3 TIMEOUT 120)
