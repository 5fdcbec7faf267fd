format: mllm-search.scenario/1
id: office-complete-02
title: A backend engineer codes at his cubicle after the stand-up
environment: office
schedule_type: complete
start_time: "10:15"
time_limit_min: 45
robot_start: {region: cafeteria}
query: >-
  Find Raj Patel, a software engineer in a grey hoodie with over-ear headphones, and give him the
  replacement laptop charger IT left for him.
target:
  name: Raj Patel
  appearance: {role: engineer, clothing: grey hoodie, accessories: [headphones]}
  itinerary:
    - {region: meeting_rooms_central, from: "09:00", to: "09:58", activity: backend stand-up, near: table}
    - {region: cubicles_east, from: "10:02", to: "12:00", activity: focused coding, near: desk}
    - {region: cafeteria, from: "12:05", to: "13:00", activity: lunch, near: table}
user_schedule:
  - "09:00-10:00 backend stand-up in the Central Meeting Rooms"
  - "10:00-12:00 focused coding at his desk in the East Cubicles"
  - "12:00-13:00 lunch in the Cafeteria"
  - "14:00-15:00 code review in the North Meeting Rooms"
database:
  - "Central Meeting Rooms: the 09:00-10:00 backend stand-up (Raj Patel, Mei Lin, Felix Wagner) ended on time."
  - "North Meeting Rooms booked 14:00-15:00 by Raj Patel: code review."
  - "IT ticket #4402: printer jam at the West Cubicles printer, resolved 09:40."
  - "Desk allocation: Raj Patel, East Cubicles desk E-9."
distractors:
  - name: Felix Wagner
    appearance: {role: engineer, clothing: grey hoodie}
    itinerary:
      - {region: cubicles_west, from: "10:00", to: "12:00", activity: coding, near: desk}
  - name: Mei Lin
    appearance: {role: engineer, clothing: blue hoodie, accessories: [headphones]}
    itinerary:
      - {region: open_cubicles, from: "10:00", to: "12:30", activity: coding, near: computer}
  - name: Carla Diaz
    appearance: {role: employee, clothing: white shirt}
    itinerary:
      - {region: cafeteria, from: "10:00", to: "10:40", activity: coffee break, near: table}
      - {region: open_cubicles, from: "10:45", to: "12:00", activity: desk work, near: desk}
rationale: >-
  The complete schedule has Raj coding at his East Cubicles desk 10:00-12:00; the stand-up ended
  on time, so at 10:15 he is there. Felix wears the same grey hoodie without headphones (West
  Cubicles) and Mei has headphones but a blue hoodie.
