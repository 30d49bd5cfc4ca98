poinsot_add_library(synthesis
  PUBLIC_DEPS poinsot::closure poinsot::geometry
  PRIVATE_DEPS TBB::tbb fcl Threads::Threads)
