format: mllm-search.scenario/1
id: office-shifted-04
title: The all-hands moves from the cafeteria to the conference room
environment: office
schedule_type: shifted
start_time: "15:15"
time_limit_min: 45
robot_start: {region: reception_area}
query: >-
  Find Omar Farouk, an engineer in a white t-shirt carrying a laptop, and tell him his parcel has
  arrived at the front desk.
target:
  name: Omar Farouk
  appearance: {role: engineer, clothing: white t-shirt, accessories: [laptop]}
  itinerary:
    - {region: open_cubicles, from: "13:00", to: "14:55", activity: coding, near: computer}
    - {region: conference_room, from: "14:59", to: "16:05", activity: all-hands meeting, near: chair}
    - {region: open_cubicles, from: "16:09", to: "18:00", activity: coding, near: computer}
user_schedule:
  - "13:00-15:00 coding at his desk in the Open Cubicles"
  - "15:00-16:00 all-hands meeting in the Cafeteria"
  - "16:00-18:00 coding at his desk in the Open Cubicles"
database:
  - "14:10 Announcement: the 15:00-16:00 all-hands is moved from the Cafeteria to the Conference Room because the Cafeteria is hosting a catering tasting; remote staff join by video."
  - "Cafeteria: closed to staff 14:30-16:30 for a catering tasting."
  - "Front desk: parcel for Omar Farouk received 14:50."
  - "Executive Office: the CEO joins the all-hands by video."
distractors:
  - name: Felix Wagner
    appearance: {role: engineer, clothing: white t-shirt}
    itinerary:
      - {region: conference_room, from: "14:58", to: "16:05", activity: all-hands meeting, near: chair}
  - name: Chef Maria Lopez
    appearance: {role: caterer, clothing: white chef jacket, accessories: [apron]}
    itinerary:
      - {region: cafeteria, from: "14:30", to: "16:30", activity: catering tasting, near: kitchen counter}
  - name: Isabel Cruz
    appearance: {role: manager, clothing: black dress, accessories: [microphone]}
    itinerary:
      - {region: conference_room, from: "14:50", to: "16:05", activity: presenting the all-hands, near: whiteboard}
  - name: Amir Haddad
    appearance: {role: engineer, clothing: grey t-shirt, accessories: [laptop]}
    itinerary:
      - {region: open_cubicles, from: "14:00", to: "17:00", activity: on-call, near: computer}
rationale: >-
  His schedule says the all-hands is in the Cafeteria, but the announcement moved it to the
  Conference Room, and the Cafeteria is closed for a tasting, so at 15:15 Omar sits in the
  Conference Room until 16:05. Felix Wagner, also there, wears the same white t-shirt without a
  laptop.
