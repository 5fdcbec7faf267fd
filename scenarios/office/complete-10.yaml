format: mllm-search.scenario/1
id: office-complete-10
title: A receptionist covers the back entrance desk over lunch
environment: office
schedule_type: complete
start_time: "12:20"
time_limit_min: 45
robot_start: {region: reception_area}
query: >-
  Find Grace Kim, the receptionist in a burgundy cardigan with a headset, and give her the visitor
  badges that were just printed.
target:
  name: Grace Kim
  appearance: {role: receptionist, clothing: burgundy cardigan, accessories: [headset]}
  itinerary:
    - {region: reception_area, from: "08:00", to: "11:58", activity: front desk, near: reception desk}
    - {region: back_lobby, from: "12:02", to: "14:00", activity: covering the back entrance desk, near: reception desk}
    - {region: reception_area, from: "14:04", to: "17:00", activity: front desk, near: reception desk}
user_schedule:
  - "08:00-12:00 front desk at the Reception Area"
  - "12:00-14:00 covering the back entrance desk in the Back Lobby"
  - "14:00-17:00 front desk at the Reception Area"
database:
  - "Back entrance desk staffed 12:00-14:00 by Grace Kim while security guard Ben Ortiz takes his lunch break."
  - "Front desk staffed 12:00-14:00 by Julia Park (receptionist)."
  - "Elevator maintenance on Saturday 08:00-10:00."
distractors:
  - name: Julia Park
    appearance: {role: receptionist, clothing: burgundy cardigan}
    itinerary:
      - {region: reception_area, from: "11:55", to: "14:00", activity: front desk, near: reception desk}
  - name: Ben Ortiz
    appearance: {role: security guard, clothing: black uniform, accessories: [radio]}
    itinerary:
      - {region: staff_kitchen, from: "12:00", to: "13:00", activity: lunch break, near: table}
      - {region: back_lobby, from: "13:04", to: "18:00", activity: back entrance desk, near: reception desk}
  - name: Yuki Sato
    appearance: {role: visitor, clothing: cream coat, accessories: [handbag]}
    itinerary:
      - {region: reception_area, from: "12:10", to: "12:40", activity: waiting for her host, near: sofa}
      - {region: cafeteria, from: "12:45", to: "13:30", activity: lunch meeting, near: table}
rationale: >-
  The complete schedule moves Grace to the back entrance desk in the Back Lobby 12:00-14:00. The
  robot starts at the front desk, where Julia Park sits in the same burgundy cardigan but
  without a headset, so a careless match there is wrong.
