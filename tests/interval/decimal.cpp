// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 2923 "lit/interval.nw"
#include <random>
#include <sstream>
#include "verimob/interval.hpp"
#include "../support/prelude.hpp"

TEST_CASE("decimal strings are enclosed tightly", "[interval][decimal]") {
    const Interval t("0.1");
    CHECK(cmp(Big(t.lower()) * Big(10.0), Big(1.0)) < 0);
    CHECK(cmp(Big(t.upper()) * Big(10.0), Big(1.0)) > 0);
    CHECK(std::nextafter(t.lower(), 1.0) == t.upper());
    CHECK(is_point(Interval("0.5")));
    CHECK(is_point(Interval("-3")));
    const Interval g = 9.81_iv;
    CHECK(cmp(Big(g.lower()) * Big(100.0), Big(981.0)) < 0);
    CHECK(cmp(Big(g.upper()) * Big(100.0), Big(981.0)) > 0);
    const Interval box("[0.99, 1.01]");
    CHECK(cmp(Big(box.lower()) * Big(100.0), Big(99.0)) <= 0);
    CHECK(cmp(Big(box.upper()) * Big(100.0), Big(101.0)) >= 0);
    CHECK(Interval(" -11e-2 ") == Interval("-0.11"));
    CHECK(decimal<Interval>("0.43") == 0.43_iv);
    CHECK(decimal<double>("0.43") == 0.43);
}

TEST_CASE("printing rounds outward and round-trips", "[interval][decimal]") {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> c(-1e3, 1e3), e(-15.0, 2.0);
    for (int i = 0; i < 3000; ++i) {
        const double m = c(rng), w = std::pow(10.0, e(rng));
        const Interval x(m - w, m + w);
        const int digits = 1 + i % 17;
        const Interval back(to_string(x, digits));
        INFO(x << " printed with " << digits << " digits as " << to_string(x, digits));
        CHECK(subset(x, back));
        if (digits == 17) {
            CHECK(back.lower() >= std::nextafter(x.lower(), -HUGE_VAL));
            CHECK(back.upper() <= std::nextafter(x.upper(), HUGE_VAL));
        }
    }
    std::ostringstream os;
    os << Interval(1.0) / Interval(3.0);
    CHECK(os.str() == "[3.3333333333333331e-01, 3.3333333333333338e-01]");
}

TEST_CASE("malformed decimals are rejected with the string named", "[interval][decimal][errors]") {
    for (const char* bad : {"", "abc", "1.0x", "nan", "inf", "[1,", "[2, 1]", "[1 2]", "1,5"}) {
        INFO("input \"" << bad << "\"");
        CHECK_THROWS_AS(Interval(std::string_view(bad)), IntervalError);
    }
    CHECK_THROWS_WITH(Interval("1.0x"), Catch::Matchers::Contains("\"1.0x\""));
    CHECK_THROWS_WITH(Interval("[2, 1]"), Catch::Matchers::Contains("inverted"));
}
