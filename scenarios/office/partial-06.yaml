format: mllm-search.scenario/1
id: office-partial-06
title: The CFO rehearses the board presentation in a quiet south meeting room
environment: office
schedule_type: partial
start_time: "15:05"
time_limit_min: 45
robot_start: {region: reception_area}
query: >-
  Find Daniel Brandt, the CFO in a charcoal suit with glasses and a USB clicker; he told his
  assistant he would be rehearsing the board presentation until 16:00. Give him the updated
  revenue slide printout.
target:
  name: Daniel Brandt
  appearance: {role: executive, clothing: charcoal suit, accessories: [glasses, clicker]}
  itinerary:
    - {region: private_offices, from: "13:00", to: "14:25", activity: preparing slides, near: desk}
    - {region: meeting_rooms_south, from: "14:30", to: "16:00", activity: rehearsing the board presentation}
    - {region: conference_room, from: "16:05", to: "17:30", activity: board meeting, near: table}
user_schedule:
  - "09:00-12:00 finance reviews in his office in the Private Offices"
  - "12:00-14:00 lunch and slide preparation in his office in the Private Offices"
  - "16:00-17:30 board meeting in the Conference Room"
database:
  - "South Meeting Rooms booked 14:30-16:00 by Daniel Brandt: board presentation rehearsal (quiet room, please do not disturb)."
  - "Central Meeting Rooms booked 14:00-15:00 by Daniel Brandt: rehearsal (cancelled, replaced by the South Meeting Rooms booking)."
  - "Conference Room booked 16:00-17:30 by Margaret Okafor: board meeting; set up from 15:30 by facilities."
  - "Reception: board members arrive from 15:45."
distractors:
  - name: Paul Young
    appearance: {role: executive, clothing: charcoal suit, accessories: [glasses]}
    itinerary:
      - {region: reception_area, from: "14:50", to: "15:40", activity: early board member waiting, near: sofa}
      - {region: conference_room, from: "15:45", to: "17:30", activity: board meeting, near: chair}
  - name: Laura Bianchi
    appearance: {role: assistant, clothing: cream blouse, accessories: [clipboard]}
    itinerary:
      - {region: conference_room, from: "15:00", to: "17:30", activity: setting up the board meeting, near: table}
  - name: Henrik Olsen
    appearance: {role: manager, clothing: beige sweater}
    itinerary:
      - {region: cubicles_east, from: "14:00", to: "17:00", activity: desk work, near: desk}
rationale: >-
  The schedule has a 2-hour gap 14:00-16:00. The query says he rehearses until 16:00, and his
  only live booking for that is the South Meeting Rooms 14:30-16:00 (the Central one is
  cancelled), so at 15:05 Daniel is there; he then walks to the Conference Room at 16:00, after
  the search window. Paul Young, waiting in the Reception Area where the robot starts, wears the
  same charcoal suit and glasses but has no clicker.
