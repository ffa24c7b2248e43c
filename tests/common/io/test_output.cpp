// common/io/output: text tables as CSV.
#include "common/io/output.hpp"

#include <gtest/gtest.h>

TEST(OutputTable, CsvQuotesTextWithCommasQuotesAndLineBreaks) {
    common::Table t({"name", "value", "note"});
    t.row().add("plain").add(1.5).add("a, b");
    t.row().add("say \"hi\"").add(2.0).add("two\nlines");
    EXPECT_EQ(t.csv(), "name,value,note\nplain,1.5,\"a, b\"\n\"say \"\"hi\"\"\",2,\"two\nlines\"\n");
}
