// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/ulog/handler.hpp — the callback interface a Reader drives while it walks a file.
//
// Override what you need; every callback defaults to doing nothing. Callbacks come in file order.
// on_header_complete() comes exactly once: before the first message of the data section (the
// first add-subscription or logged string), or at the end if the file has no data section.
#pragma once

#include "nrtrack/ulog/error.hpp"
#include "nrtrack/ulog/messages.hpp"

namespace nrtrack::ulog {

class DataHandler {
 public:
  virtual ~DataHandler() = default;

  virtual void on_file_header(const FileHeader&) {}
  virtual void on_flag_bits(const FlagBits&) {}
  virtual void on_format(const FormatMessage&) {}
  virtual void on_info(const InfoMessage&) {}
  virtual void on_multi_info(const MultiInfoMessage&) {}
  virtual void on_parameter(const ParameterMessage&) {}
  virtual void on_parameter_default(const ParameterDefaultMessage&) {}
  virtual void on_header_complete() {}
  virtual void on_add_subscription(const AddSubscriptionMessage&) {}
  virtual void on_remove_subscription(const RemoveSubscriptionMessage&) {}
  virtual void on_data(const DataMessage&) {}
  virtual void on_logged_string(const LoggedStringMessage&) {}
  virtual void on_dropout(const DropoutMessage&) {}
  virtual void on_sync(const SyncMessage&) {}
  // Recoverable errors, and a fatal one just before the Reader throws UlogError for it.
  virtual void on_error(const ParseError&) {}
};

}  // namespace nrtrack::ulog
