format: mllm-search.scenario/1
id: office-partial-08
title: An engineer runs a Python workshop for the interns
environment: office
schedule_type: partial
start_time: "16:40"
time_limit_min: 45
robot_start: {region: open_cubicles}
query: >-
  Find Mei Lin, a senior engineer in a blue hoodie with headphones around her neck and a lanyard,
  and ask her to approve the production deploy.
target:
  name: Mei Lin
  appearance: {role: engineer, clothing: blue hoodie, accessories: [headphones, lanyard]}
  itinerary:
    - {region: open_cubicles, from: "13:00", to: "15:55", activity: coding, near: computer}
    - {region: meeting_rooms_central, from: "16:00", to: "17:30", activity: teaching the Python workshop, near: whiteboard}
    - {region: open_cubicles, from: "17:34", to: "18:30", activity: deploy review, near: computer}
user_schedule:
  - "09:00-12:00 coding at her desk in the Open Cubicles"
  - "12:00-13:00 lunch in the Cafeteria"
  - "13:00-16:00 coding at her desk in the Open Cubicles"
  - "17:30-18:30 deploy review at her desk in the Open Cubicles"
database:
  - "Learning calendar: 'Intro to Python for interns', 16:00-17:30, Central Meeting Rooms, host Mei Lin."
  - "Learning calendar: 'Excel tips', 16:00-17:00, South Meeting Rooms, host Anna Weber."
  - "Deploy 3.2 is waiting for approval since 16:20."
  - "Back Lobby: the mini fridge has been restocked."
distractors:
  - name: Amir Haddad
    appearance: {role: engineer, clothing: blue hoodie, accessories: [headphones]}
    itinerary:
      - {region: open_cubicles, from: "13:00", to: "18:30", activity: coding, near: computer}
  - name: Lily Zhou
    appearance: {role: intern, clothing: green hoodie}
    itinerary:
      - {region: meeting_rooms_central, from: "16:00", to: "17:30", activity: Python workshop, near: chair}
  - name: Jonas Eriksen
    appearance: {role: intern, clothing: white shirt, accessories: [green lanyard]}
    itinerary:
      - {region: meeting_rooms_central, from: "16:00", to: "17:30", activity: Python workshop, near: table}
  - name: Anna Weber
    appearance: {role: employee, clothing: beige sweater, accessories: [glasses]}
    itinerary:
      - {region: meeting_rooms_south, from: "16:00", to: "17:00", activity: teaching Excel tips}
rationale: >-
  The schedule has a gap 16:00-17:30, filled by the learning calendar: Mei hosts the Python
  workshop in the Central Meeting Rooms, so at 16:40 she is at the whiteboard there. The Excel
  workshop is Anna Weber's. Amir Haddad, at the Open Cubicles where the robot starts, wears the
  same blue hoodie and headphones but no lanyard.
