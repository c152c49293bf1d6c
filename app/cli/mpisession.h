// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>

namespace loco::cli {

// True when an MPI launcher (mpirun, or srun with PMI/PMIx) started this
// process; a plain `loco experiment` or `loco optimize` never touches MPI.
bool launchedByMpi();

// MPI for one `loco experiment` or `loco optimize` process started by mpirun or srun: initialises
// MPI (funneled: only the main thread calls it) and finalises it when it goes.
class MpiSession final
{
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession &) = delete;
    MpiSession &operator=(const MpiSession &) = delete;

    int rank() const { return m_rank; }
    int size() const { return m_size; }
    // Rank 0 tells every rank an int (e.g. whether the study could be opened).
    int broadcast(int value) const;
    // True on every rank when `value` is true on every rank.
    bool allAgree(bool value) const;
    // True on every rank when every rank holds rank 0's text.
    bool sameAsRankZero(const std::string &text) const;
    // Ends every rank of the job (a rank that cannot go on would leave the
    // others waiting for it).
    [[noreturn]] void abort(int code) const;

private:
    int m_rank = 0;
    int m_size = 1;
};

} // namespace loco::cli
