format: mllm-search.scenario/1
id: office-complete-04
title: An IT technician swaps docking stations in the north meeting rooms
environment: office
schedule_type: complete
start_time: "14:20"
time_limit_min: 45
robot_start: {region: cubicles_west}
query: >-
  Find Tomasz Nowak, the IT technician in a black polo shirt with a lanyard and a tool bag; the
  West Cubicles printer needs a new toner code from him.
target:
  name: Tomasz Nowak
  appearance: {role: IT technician, clothing: black polo shirt, accessories: [lanyard, tool bag]}
  itinerary:
    - {region: open_cubicles, from: "13:00", to: "13:58", activity: ticket queue at the IT desk, near: computer}
    - {region: meeting_rooms_north, from: "14:02", to: "15:30", activity: replacing the docking stations, near: computer}
    - {region: open_cubicles, from: "15:34", to: "17:00", activity: ticket queue, near: computer}
user_schedule:
  - "09:00-12:00 ticket queue at the IT desk in the Open Cubicles"
  - "12:00-13:00 lunch"
  - "13:00-14:00 ticket queue at the IT desk in the Open Cubicles"
  - "14:00-15:30 replacing the docking stations in the North Meeting Rooms"
  - "15:30-17:00 ticket queue at the IT desk in the Open Cubicles"
database:
  - "North Meeting Rooms blocked 14:00-15:30 for IT maintenance (Tomasz Nowak): new docking stations."
  - "IT desk in the Open Cubicles staffed by Jana Horak while Tomasz Nowak is in the North Meeting Rooms."
  - "West Cubicles printer: toner low warning since 13:10."
  - "Cafeteria: ice cream Friday 15:00-16:00."
distractors:
  - name: Jana Horak
    appearance: {role: IT technician, clothing: black polo shirt, accessories: [lanyard]}
    itinerary:
      - {region: open_cubicles, from: "13:00", to: "17:00", activity: IT desk cover, near: computer}
  - name: Peter Lund
    appearance: {role: employee, clothing: checked shirt}
    itinerary:
      - {region: back_lobby, from: "14:00", to: "14:40", activity: waiting for a visitor, near: chair}
      - {region: conference_room, from: "14:45", to: "16:00", activity: meeting, near: chair}
  - name: Sara Quinn
    appearance: {role: employee, clothing: beige cardigan}
    itinerary:
      - {region: cubicles_west, from: "13:30", to: "17:00", activity: desk work, near: desk}
rationale: >-
  The complete schedule and the room block put Tomasz in the North Meeting Rooms 14:00-15:30.
  The IT desk in the Open Cubicles is staffed by Jana Horak, a look-alike in the same black polo
  and lanyard but without the tool bag.
