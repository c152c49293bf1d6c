#pragma once

namespace loco::cli {

// MPI for one `loco experiment` process started by mpirun or srun: initialises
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

private:
    int m_rank = 0;
    int m_size = 1;
};

} // namespace loco::cli
