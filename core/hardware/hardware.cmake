# The robot link (docs/protocol.md). The codec is plain C++ and always built
# (the fuzz configuration has no Qt Network); the robot-side state machine,
# transports and client need QtNetwork / QtSerialPort.
target_sources(loco_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/crc32.h ${CMAKE_CURRENT_LIST_DIR}/crc32.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame.h ${CMAKE_CURRENT_LIST_DIR}/frame.cpp
  ${CMAKE_CURRENT_LIST_DIR}/framedecoder.h ${CMAKE_CURRENT_LIST_DIR}/framedecoder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/messages.h ${CMAKE_CURRENT_LIST_DIR}/messages.cpp
)
if(NOT LOCO_FUZZ)
  target_sources(loco_core PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/uploadassembler.h ${CMAKE_CURRENT_LIST_DIR}/uploadassembler.cpp
    ${CMAKE_CURRENT_LIST_DIR}/motionlimiter.h ${CMAKE_CURRENT_LIST_DIR}/motionlimiter.cpp
    ${CMAKE_CURRENT_LIST_DIR}/setpointbuffer.h ${CMAKE_CURRENT_LIST_DIR}/setpointbuffer.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robotsession.h ${CMAKE_CURRENT_LIST_DIR}/robotsession.cpp
    ${CMAKE_CURRENT_LIST_DIR}/linkurl.h ${CMAKE_CURRENT_LIST_DIR}/linkurl.cpp
    ${CMAKE_CURRENT_LIST_DIR}/transport.h ${CMAKE_CURRENT_LIST_DIR}/transport.cpp
    ${CMAKE_CURRENT_LIST_DIR}/tcptransport.h ${CMAKE_CURRENT_LIST_DIR}/tcptransport.cpp
    ${CMAKE_CURRENT_LIST_DIR}/serialtransport.h ${CMAKE_CURRENT_LIST_DIR}/serialtransport.cpp
    ${CMAKE_CURRENT_LIST_DIR}/linklistener.h ${CMAKE_CURRENT_LIST_DIR}/linklistener.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robotclient.h ${CMAKE_CURRENT_LIST_DIR}/robotclient.cpp
    # Incremental stepping for the robot emulator; a new file beside the simulator.
    ${CMAKE_CURRENT_LIST_DIR}/../sim/steppingsession.h ${CMAKE_CURRENT_LIST_DIR}/../sim/steppingsession.cpp
  )
endif()
