# loco experiment: the study runner. MPI distribution (of a study's runs, and
# of one optimization's batches) only where MPI is found.
target_sources(loco PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/experimentcommand.h ${CMAKE_CURRENT_LIST_DIR}/experimentcommand.cpp)
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  target_sources(loco PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/mpisession.h ${CMAKE_CURRENT_LIST_DIR}/mpisession.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mpischeduler.h ${CMAKE_CURRENT_LIST_DIR}/mpischeduler.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mpibatchspreader.h ${CMAKE_CURRENT_LIST_DIR}/mpibatchspreader.cpp)
  # The C API only: mpi.h in C++ would otherwise pull in the removed C++ bindings.
  target_compile_definitions(loco PRIVATE LOCO_HAVE_MPI OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  target_link_libraries(loco PRIVATE MPI::MPI_C)
endif()
