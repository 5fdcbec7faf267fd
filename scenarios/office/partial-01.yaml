format: mllm-search.scenario/1
id: office-partial-01
title: A developer disappears from his schedule for a pair-debugging session
environment: office
schedule_type: partial
start_time: "11:40"
time_limit_min: 45
robot_start: {region: cubicles_east}
query: >-
  Find Ahmed Hassan, a developer in a maroon sweatshirt with a laptop and a coffee mug, and tell
  him the QA build is ready for testing.
target:
  name: Ahmed Hassan
  appearance: {role: engineer, clothing: maroon sweatshirt, accessories: [laptop, coffee mug]}
  itinerary:
    - {region: cubicles_east, from: "09:00", to: "10:57", activity: coding, near: desk}
    - {region: meeting_rooms_north, from: "11:01", to: "12:30", activity: pair debugging with QA, near: computer}
    - {region: cafeteria, from: "12:35", to: "13:30", activity: lunch, near: table}
user_schedule:
  - "09:00-11:00 coding at his desk in the East Cubicles"
  - "12:30-13:30 lunch in the Cafeteria"
  - "13:30-17:00 coding at his desk in the East Cubicles"
database:
  - "North Meeting Rooms booked 11:00-12:30 by Ahmed Hassan: pair debugging session with QA (Rita Gomes)."
  - "Central Meeting Rooms booked 11:00-12:00 by Ahmed Hassan: sprint demo (cancelled 09:30)."
  - "QA build 2.14 finished at 11:25."
  - "Cafeteria lunch service 11:45-14:00."
distractors:
  - name: Yusuf Demir
    appearance: {role: engineer, clothing: maroon sweatshirt, accessories: [laptop]}
    itinerary:
      - {region: cubicles_east, from: "09:00", to: "13:00", activity: coding, near: desk}
  - name: Rita Gomes
    appearance: {role: QA engineer, clothing: yellow top, accessories: [coffee mug]}
    itinerary:
      - {region: meeting_rooms_north, from: "11:00", to: "12:30", activity: pair debugging, near: chair}
  - name: Chen Wei
    appearance: {role: employee, clothing: striped shirt}
    itinerary:
      - {region: back_lobby, from: "11:30", to: "12:00", activity: waiting for a courier, near: chair}
      - {region: open_cubicles, from: "12:03", to: "14:00", activity: desk work, near: desk}
rationale: >-
  The schedule has a gap 11:00-12:30. His North Meeting Rooms booking for pair debugging fills
  it; his Central Meeting Rooms demo was cancelled. At 11:40 Ahmed is in the North Meeting Rooms
  until 12:30. Yusuf Demir, at the East Cubicles where the robot starts, wears the same maroon
  sweatshirt with a laptop but no mug.
