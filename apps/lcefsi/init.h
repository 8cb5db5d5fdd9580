// Copyright (C) 2026 The lcefsi authors
// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

/// `lcefsi init`: a first scene of one's own.
namespace lcefsi::init
{

/// @return The kinds of first scene: film, gas, flap
const std::vector<std::string>& kinds();

/// @return The commented scene of a kind
/// @throws lcefsi::Error for an unknown kind, naming the allowed ones
std::string scene_text(const std::string& kind);

/// @brief Write the scene of a kind to `out`, which must not exist (a
/// user's file is never overwritten) and whose folder must
void write(const std::string& kind, const std::filesystem::path& out);

} // namespace lcefsi::init
