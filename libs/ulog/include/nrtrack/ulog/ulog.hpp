// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/ulog/ulog.hpp — everything of the ULog reader in one include.
#pragma once

#include "nrtrack/ulog/basic_type.hpp"
#include "nrtrack/ulog/container.hpp"
#include "nrtrack/ulog/error.hpp"
#include "nrtrack/ulog/format.hpp"
#include "nrtrack/ulog/handler.hpp"
#include "nrtrack/ulog/messages.hpp"
#include "nrtrack/ulog/reader.hpp"
#include "nrtrack/ulog/topic.hpp"
#include "nrtrack/ulog/value.hpp"
