// Top-level fields appended to a JSON object in a fixed order. google::protobuf::Struct would
// print them in hash order, different on every line; so each value is printed by Protobuf (which
// does the escaping) and only the joining under keys that are plain identifiers of ours is done
// here.
#pragma once

#include <google/protobuf/struct.pb.h>

#include <string>

namespace corca::cli {

class JsonFields {
 public:
  void add(const char* key, const google::protobuf::Value& value);
  void add(const char* key, const std::string& s);
  void add(const char* key, double number);
  void addNull(const char* key);
  // `object` is a JSON object printed by Protobuf ("{}" or "{...}"), so its last character
  // closes it; the fields go in before that, in the order they were added.
  std::string appendedTo(std::string object) const;

 private:
  std::string body_;
};

}  // namespace corca::cli
