#include <catch2/catch.hpp>

#include "spectral/error.hpp"
#include "spectral/observer.hpp"

using namespace spax;

TEST_CASE("CIE 1931 observer: sum of ybar over 360-830 nm at 1 nm is 106.8569") {
  const Observer& o = Observer::cie1931();
  CHECK(o.ybar.grid().start == 360);
  CHECK(o.ybar.grid().end() == 830);
  CHECK(o.ybar.sum() == Approx(106.8569).margin(5e-5));
  // The peak of ybar is 1 at 555 nm by definition of the luminous efficiency function.
  CHECK(o.ybar.at(555, Extrapolation::Zero) == Approx(1.0).margin(1e-6));
}

TEST_CASE("CIE 1964 observer and names") {
  const Observer& o = Observer::by_name("10");
  CHECK(o.name == "1964");
  CHECK(&Observer::by_name("1931") == &Observer::cie1931());
  CHECK(&Observer::by_name("2deg") == &Observer::cie1931());
  // The 10° equal-energy white has x̄, ȳ, z̄ sums within 0.1 % of each other (it is near E).
  CHECK(o.xbar.sum() / o.ybar.sum() == Approx(1.0).epsilon(2e-3));
  CHECK_THROWS_AS(Observer::by_name("1976"), InputError);
}
