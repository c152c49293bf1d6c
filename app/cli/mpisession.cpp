#include "mpisession.h"

#include <mpi.h>

namespace loco::cli {

MpiSession::MpiSession()
{
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
}

MpiSession::~MpiSession()
{
    MPI_Finalize();
}

int MpiSession::broadcast(int value) const
{
    MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return value;
}

} // namespace loco::cli
