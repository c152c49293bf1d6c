// SPDX-License-Identifier: GPL-3.0-or-later
#include "mpisession.h"

#include <mpi.h>

#include <cstdlib>

namespace loco::cli {

bool launchedByMpi()
{
    for (const char *name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
        if (std::getenv(name))
            return true;
    }
    return false;
}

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

bool MpiSession::allAgree(bool value) const
{
    int mine = value ? 1 : 0, all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return all == 1;
}

bool MpiSession::sameAsRankZero(const std::string &text) const
{
    long long length = static_cast<long long>(text.size());
    MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    std::string zero = m_rank == 0 ? text : std::string(static_cast<std::size_t>(length), '\0');
    MPI_Bcast(zero.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
    return allAgree(zero == text);
}

void MpiSession::abort(int code) const
{
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code); // MPI_Abort does not return; this says so to the compiler
}

} // namespace loco::cli
