#include "study/mpi/mpi_plugin.hpp"

#include <mpi.h>

#include <climits>

extern "C" {

int evonav_mpi_init(int* argc, char*** argv) {
  int provided = 0;
  return MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) == MPI_SUCCESS ? 0 : 1;
}

int evonav_mpi_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int evonav_mpi_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

int evonav_mpi_local_size() {
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int n = 1;
  MPI_Comm_size(node, &n);
  MPI_Comm_free(&node);
  return n;
}

int evonav_mpi_send(int to, int tag, const char* data, long long size) {
  if (size > INT_MAX) return 1;
  return MPI_Send(data, static_cast<int>(size), MPI_BYTE, to, tag, MPI_COMM_WORLD) == MPI_SUCCESS ? 0 : 1;
}

int evonav_mpi_probe(int* from, int* tag, long long* size) {
  MPI_Status st;
  int flag = 0;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
  if (!flag) return 0;
  int count = 0;
  MPI_Get_count(&st, MPI_BYTE, &count);
  *from = st.MPI_SOURCE;
  *tag = st.MPI_TAG;
  *size = count;
  return 1;
}

int evonav_mpi_recv(int from, int tag, char* data, long long size) {
  return MPI_Recv(data, static_cast<int>(size), MPI_BYTE, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE) == MPI_SUCCESS
             ? 0
             : 1;
}

void evonav_mpi_finalize() { MPI_Finalize(); }

void evonav_mpi_abort(int code) { MPI_Abort(MPI_COMM_WORLD, code); }

}  // extern "C"
