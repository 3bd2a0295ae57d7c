#include "engine/hardware/robotiq/gripper_register_bank.h"

#include "engine/hardware/robotiq/robotiq_register_codec.h"

namespace slip::hw {

GripperRegisterBank::GripperRegisterBank() noexcept {
  // a gripper after power-up: not activated, no request
  RobotiqGripperStatus reset;
  reset.g_act = 0;
  reset.g_sta = 0;
  PackRobotiqStatus(reset, status_.data());
}

RobotiqGripperRequest GripperRegisterBank::Request() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return UnpackRobotiqRequest(request_.data());
}

std::uint64_t GripperRegisterBank::request_writes() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return request_writes_;
}

void GripperRegisterBank::SetStatus(const RobotiqGripperStatus& status, std::uint8_t current) noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  PackRobotiqStatus(status, status_.data(), current);
}

GripperBlock GripperRegisterBank::RequestBytes() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return request_;
}

void GripperRegisterBank::WriteRequestBytes(std::size_t offset, const std::uint8_t* data, std::size_t size) noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = 0; i < size && offset + i < request_.size(); ++i) request_[offset + i] = data[i];
  ++request_writes_;
}

GripperBlock GripperRegisterBank::ReadStatusBytes() noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  ++status_reads_;
  return status_;
}

std::uint64_t GripperRegisterBank::status_reads() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_reads_;
}

}  // namespace slip::hw
