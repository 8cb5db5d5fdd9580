// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
//
// Test main: one lcefsi::Runtime (MPI, PETSc/SLEPc, logging) around GoogleTest.
// Tests run in declared order on every rank; only rank 0 prints results.
#include "common/Runtime.h"

#include <gtest/gtest.h>

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  lcefsi::Runtime runtime(argc, argv);
  if (lcefsi::Runtime::rank() != 0)
  {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int failed = RUN_ALL_TESTS();
  // A failure on any rank fails the run on every rank.
  int any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return any;
}
