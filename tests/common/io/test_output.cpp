// common/io/output: text tables as CSV.
#include "common/io/output.hpp"

#include <gtest/gtest.h>

TEST(OutputTable, CsvQuotesTextWithCommasQuotesAndLineBreaks) {
    common::Table t({"name", "value", "note"});
    t.row().add("plain").add(1.5).add("a, b");
    t.row().add("say \"hi\"").add(2.0).add("two\nlines");
    EXPECT_EQ(t.csv(), "name,value,note\nplain,1.5,\"a, b\"\n\"say \"\"hi\"\"\",2,\"two\nlines\"\n");
}

TEST(OutputTable, FirstColumnsKeepsTheLeadingColumnsOfEveryRow) {
    common::Table t({"a", "b", "c"});
    t.row().add(1.0).add("x").add(3.0);
    t.row().add(4.0).add("y").add(6.0);
    EXPECT_EQ(t.first_columns(2).csv(), "a,b\n1,x\n4,y\n");
    EXPECT_EQ(t.first_columns(0).rows(), 2u);
    EXPECT_EQ(t.first_columns(5).csv(), t.csv());
}
