#include "tools/corca/sweep/json_fields.h"

#include <google/protobuf/util/json_util.h>

#include <stdexcept>

namespace corca::cli {

void JsonFields::add(const char* key, const google::protobuf::Value& value) {
  std::string json;
  if (!google::protobuf::util::MessageToJsonString(value, &json).ok())
    throw std::runtime_error(std::string("cannot print field ") + key + " as JSON");
  body_ += (body_.empty() ? "\"" : ",\"") + std::string(key) + "\":" + json;
}

void JsonFields::add(const char* key, const std::string& s) {
  google::protobuf::Value value;
  value.set_string_value(s);
  add(key, value);
}

void JsonFields::add(const char* key, double number) {
  google::protobuf::Value value;
  value.set_number_value(number);
  add(key, value);
}

void JsonFields::addNull(const char* key) {
  google::protobuf::Value value;
  value.set_null_value(google::protobuf::NULL_VALUE);
  add(key, value);
}

std::string JsonFields::appendedTo(std::string object) const {
  if (body_.empty()) return object;
  object.pop_back();
  return object + (object.size() > 1 ? "," : "") + body_ + "}";
}

}  // namespace corca::cli
