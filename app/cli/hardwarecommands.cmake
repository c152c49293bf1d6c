# The hardware verbs: push, stop, set-failed, telemetry, robot-info (docs/protocol.md).
target_sources(loco PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/linkcommand.h ${CMAKE_CURRENT_LIST_DIR}/linkcommand.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pushcommand.h ${CMAKE_CURRENT_LIST_DIR}/pushcommand.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stopcommand.h ${CMAKE_CURRENT_LIST_DIR}/stopcommand.cpp
  ${CMAKE_CURRENT_LIST_DIR}/setfailedcommand.h ${CMAKE_CURRENT_LIST_DIR}/setfailedcommand.cpp
  ${CMAKE_CURRENT_LIST_DIR}/telemetrycommand.h ${CMAKE_CURRENT_LIST_DIR}/telemetrycommand.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robotinfocommand.h ${CMAKE_CURRENT_LIST_DIR}/robotinfocommand.cpp
)
target_link_libraries(loco PRIVATE Qt6::Network Qt6::SerialPort)
