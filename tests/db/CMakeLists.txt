recto_add_test(db_catalogue_test SOURCES catalogue_test.cpp DEPS recto::db SQLite::SQLite3 LABELS db)
recto_add_test(db_book_test SOURCES book_test.cpp DEPS recto::db SQLite::SQLite3 LABELS db)
recto_add_test(db_master_import_test SOURCES master_import_test.cpp fsck_test.cpp DEPS recto::db LABELS db)
recto_add_test(db_import_crash_test SOURCES import_crash_test.cpp DEPS recto::db LABELS db TIMEOUT 600)
