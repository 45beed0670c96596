// The MPI library's part of evonav, as a small shared library (libevonav_mpi.so) with a C interface that the command
// line opens only when it was started by mpirun or srun (tools/mpi.cpp), so that no other command pays for
// loading MPI and a build without MPI still runs everything else. It moves byte strings between ranks; the
// scheduling is study/mpi_scheduler.cpp.
#pragma once

#include <cstddef>

extern "C" {
// MPI_Init_thread (funneled: only the thread that called it calls MPI). 0 on success.
int evonav_mpi_init(int* argc, char*** argv);
int evonav_mpi_rank();
int evonav_mpi_size();
// The ranks of the job on this node (MPI_COMM_TYPE_SHARED), for the default --threads.
int evonav_mpi_local_size();
// 0 on success.
int evonav_mpi_send(int to, int tag, const char* data, long long size);
// Whether a message is waiting (1) or not (0), with its sender, tag and size (MPI_Iprobe: never blocks).
int evonav_mpi_probe(int* from, int* tag, long long* size);
// Receives the message that probe announced. 0 on success.
int evonav_mpi_recv(int from, int tag, char* data, long long size);
void evonav_mpi_finalize();
// Ends every rank of the job (MPI_Abort).
void evonav_mpi_abort(int code);
}
