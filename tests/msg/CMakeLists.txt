# msg/ contracts: layouts and names, plus a segment round trip between two attachments; the
# shm contract is one typed suite over every record that crosses a process (issue 16).
fsae_test(msg_tests
  SOURCES msg_contract_test.cpp shm_contract_test.cpp
  DEPS fsae::fsae_msg_segments
  LABELS unit)
