format: mllm-search.scenario/1
id: office-partial-07
title: A support rep back from the dentist works from his hot desk
environment: office
schedule_type: partial
start_time: "13:10"
time_limit_min: 45
robot_start: {region: back_lobby}
query: >-
  Find Noah Williams, a customer support rep in a checked flannel shirt with a headset, and tell
  him an angry customer is holding on line 2.
target:
  name: Noah Williams
  appearance: {role: support representative, clothing: checked flannel shirt, accessories: [headset]}
  itinerary:
    - {region: cubicles_west, from: "13:02", to: "14:20", activity: customer calls, near: desk}
    - {region: staff_kitchen, from: "14:23", to: "15:00", activity: late lunch, near: microwave}
user_schedule:
  - "08:00-09:00 support team stand-up in the Central Meeting Rooms"
  - "15:00-17:00 escalation queue at his desk"
database:
  - "HR absence record: Noah Williams, dentist appointment 09:00-12:30."
  - "Badge log 12:58: Noah Williams entered through the front entrance."
  - "Hot-desk system 13:02: Noah Williams checked in at West Cubicles desk W-14 for the rest of the day."
  - "Team chat 13:00 Noah Williams: 'back, catching up on calls at my desk, late lunch in the Staff Kitchen around 14:20'."
  - "North Meeting Rooms booked 13:00-14:00 by Chen Wei (support): escalation call."
distractors:
  - name: Chen Wei
    appearance: {role: support representative, clothing: checked flannel shirt}
    itinerary:
      - {region: meeting_rooms_north, from: "12:55", to: "14:00", activity: escalation call, near: desk}
  - name: Ava Brooks
    appearance: {role: support representative, clothing: purple sweater, accessories: [headset]}
    itinerary:
      - {region: cubicles_west, from: "12:30", to: "17:00", activity: customer calls, near: desk}
  - name: Ben Ortiz
    appearance: {role: security guard, clothing: black uniform, accessories: [radio]}
    itinerary:
      - {region: back_lobby, from: "13:00", to: "18:00", activity: back entrance desk, near: reception desk}
rationale: >-
  Incomplete schedule: nothing is known 09:00-15:00. He was at the dentist until 12:30, badged
  in at 12:58, checked in at West Cubicles desk W-14 at 13:02 and says he is catching up on calls
  there, so at 13:10 Noah is in the West Cubicles (until 14:20, after the search window). Chen Wei,
  in the same checked shirt without a headset, has the North Meeting Rooms booking near the
  robot's start; Ava Brooks has a headset but a purple sweater.
