// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include "photo/photostrain.h"
#include "photo/schedule.h"
