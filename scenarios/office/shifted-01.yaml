format: mllm-search.scenario/1
id: office-shifted-01
title: Sprint planning overruns and keeps the product manager in the meeting room
environment: office
schedule_type: shifted
start_time: "10:20"
time_limit_min: 45
robot_start: {region: cubicles_west}
query: >-
  Find Lena Fischer, the product manager in a mint green blouse with a laptop, and tell her the
  customer demo moved to Friday.
target:
  name: Lena Fischer
  appearance: {role: manager, clothing: mint green blouse, accessories: [laptop]}
  itinerary:
    - {region: meeting_rooms_central, from: "08:58", to: "10:58", activity: sprint planning running late, near: whiteboard}
    - {region: cubicles_west, from: "11:03", to: "12:30", activity: desk work, near: desk}
user_schedule:
  - "09:00-10:00 sprint planning in the Central Meeting Rooms"
  - "10:00-11:30 backlog grooming at her desk in the West Cubicles"
  - "11:30-12:30 one-on-ones at her desk in the West Cubicles"
database:
  - "10:02 Central Meeting Rooms: the sprint planning booking of Lena Fischer was extended from 10:00 to 11:00; the team has not finished estimating."
  - "Team chat 10:05 Lena Fischer: 'planning is running long, back at my desk around 11'."
  - "South Meeting Rooms booked 10:00-11:00 by Mark Stein: vendor call (cancelled)."
  - "Staff Kitchen: birthday cake for Tom Reyes at 15:00."
distractors:
  - name: Sophie Laurent
    appearance: {role: manager, clothing: mint green blouse}
    itinerary:
      - {region: cubicles_west, from: "09:30", to: "12:30", activity: desk work, near: desk}
  - name: Kofi Mensah
    appearance: {role: engineer, clothing: orange t-shirt, accessories: [laptop]}
    itinerary:
      - {region: meeting_rooms_central, from: "08:58", to: "10:58", activity: sprint planning, near: chair}
      - {region: cubicles_east, from: "11:02", to: "12:30", activity: coding, near: desk}
  - name: Mark Stein
    appearance: {role: manager, clothing: blue shirt}
    itinerary:
      - {region: cubicles_west, from: "10:00", to: "12:00", activity: desk work, near: desk}
rationale: >-
  The schedule puts Lena at her West Cubicles desk from 10:00, but the booking was extended to
  11:00 and her own message says planning runs long, so at 10:20 she is still in the Central
  Meeting Rooms; she returns to the West Cubicles at about 11:03. Sophie Laurent, at the West
  Cubicles where the robot starts, wears the same mint blouse but has no laptop.
