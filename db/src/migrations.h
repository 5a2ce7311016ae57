#pragma once
// The catalogue's forward-only migrations, embedded from db/migrations/*.sql.
#include <string>
#include <vector>

namespace recto::db {

struct Migration {
  int version;       // the user_version the catalogue has after applying it
  const char* name;  // file name, for messages
  const char* sql;
};

const std::vector<Migration>& migrations();

}  // namespace recto::db
