#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "gaitdds/service/dds_session.hpp"

namespace gaitdds::test {

inline const std::string kShippedProfiles = std::string(GAITDDS_DEPLOY_DIR) + "/qos/gaitdds_profiles.xml";

// A fixture whose tests share one participant with the shipped QoS profiles
// on domain kDomainId, private to the suite so that suites never meet.
template <int kDomainId>
class DdsSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    service::load_qos_profiles(kShippedProfiles);
    service::DdsOptions options;
    options.profiles_file = kShippedProfiles;
    options.domain_id = kDomainId;
    options.participant_name = "gaitdds-test-" + std::to_string(kDomainId);
    session_ = std::make_unique<service::DdsSession>(options);
  }
  static void TearDownTestSuite() { session_.reset(); }

  static inline std::unique_ptr<service::DdsSession> session_;
};

}  // namespace gaitdds::test
