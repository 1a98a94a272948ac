# msg/ contracts: layouts and names, plus a segment round trip between two attachments.
fsae_test(msg_tests
  SOURCES msg_contract_test.cpp
  DEPS fsae::fsae_msg_segments
  LABELS unit)
