# SPDX-License-Identifier: GPL-3.0-or-later
# The robot link (docs/protocol.md). The codec is plain C++ and always built
# (the fuzz configuration has no Qt Network); the robot-side state machine,
# transports and client need QtNetwork / QtSerialPort.
target_sources(loco_core PRIVATE
  crc32.h crc32.cpp
  frame.h frame.cpp
  framedecoder.h framedecoder.cpp
  messages.h messages.cpp
  linkkey.h linkkey.cpp
  messagetraits.h
  linkguard.h linkguard.cpp
)
if(NOT LOCO_FUZZ)
  target_sources(loco_core PRIVATE
    uploadassembler.h uploadassembler.cpp
    motionlimiter.h motionlimiter.cpp
    modulediagnoser.h modulediagnoser.cpp
    walktrace.h walktrace.cpp
    setpointbuffer.h setpointbuffer.cpp
    robotsession.h robotsession.cpp
    librarybundle.h librarybundle.cpp
    gaitswitcher.h gaitswitcher.cpp
    linkurl.h linkurl.cpp
    transport.h transport.cpp
    tcptransport.h tcptransport.cpp
    serialtransport.h serialtransport.cpp
    linklistener.h linklistener.cpp
    pairingstore.h pairingstore.cpp
    robotclient.h robotclient.cpp
    setpointstreamer.h setpointstreamer.cpp
  calibrationstreamer.h calibrationstreamer.cpp
    robotprofile.h robotprofile.cpp
    posesample.h
    poselineparser.h poselineparser.cpp
    poseurl.h poseurl.cpp
    posesource.h posesource.cpp
    tcpposesource.h tcpposesource.cpp
    udpposesource.h udpposesource.cpp
    trialmeasurement.h trialmeasurement.cpp
    trialrunner.h trialrunner.cpp
  )
endif()
