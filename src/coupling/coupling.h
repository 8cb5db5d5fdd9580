// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "coupling/Acceleration.h"
#include "coupling/Aitken.h"
#include "coupling/ConstantRelaxation.h"
#include "coupling/ConvergenceMeasure.h"
#include "coupling/CouplingParameters.h"
#include "coupling/IqnIls.h"
#include "coupling/interface_vector.h"
#include "coupling/iterate.h"
